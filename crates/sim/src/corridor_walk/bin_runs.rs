//! Where a radial model holds a kind of object: its occupied bins as runs round the circle.

use cmpack_vision::sonar::SonarObjectKind;
use cmpack_world::RadialModel;

/// The runs of consecutive occupied bins of `kind` round the circle, as (first bin, length).
pub fn bin_runs(model: &RadialModel, kind: SonarObjectKind) -> Vec<(usize, usize)> {
    let bins = model.bin_count();
    let occupied = |bin: usize| model.entry(kind, bin % bins).is_some();
    let Some(start) = (0..bins).find(|&bin| !occupied(bin)) else {
        return if bins > 0 { vec![(0, bins)] } else { Vec::new() };
    };
    let mut runs = Vec::new();
    let mut offset = 0;
    while offset < bins {
        let bin = start + offset;
        if occupied(bin) {
            let length = (0..bins - offset).take_while(|step| occupied(bin + step)).count();
            runs.push((bin % bins, length));
            offset += length;
        } else {
            offset += 1;
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_geometry::Point2;
    use cmpack_world::{RadialEntry, RadialParameters};

    #[test]
    fn runs_of_bins_wrap_round_the_circle() {
        let mut model = RadialModel::new(RadialParameters::default()).unwrap();
        let entry = Some(RadialEntry::at(Point2::new(1.0, 0.0), 0.0));
        for bin in [70, 71, 0, 1, 5, 6] {
            model.set(SonarObjectKind::Wall, bin, entry);
        }
        assert_eq!(bin_runs(&model, SonarObjectKind::Wall), [(5, 2), (70, 4)]);
        assert!(bin_runs(&model, SonarObjectKind::Ball).is_empty());
    }
}
