//! Filled contours: potential values cut into bands, each drawn in a colour from dark (low) to light
//! (high), as the CMPack'02 report's Figures 10 and 11 shade theirs (darker is lower). The bands'
//! edges are spaced as squares, finely near the lowest value, so that the shape of the minima shows
//! beside the steep walls and biases.

use plotters::style::RGBColor;

/// How many bands.
const BAND_COUNT: usize = 16;
/// The bands reach up to this quantile of the values; higher values share the top band.
const TOP_QUANTILE: f64 = 0.95;
/// The colour ramp from the lowest band to the highest (dark indigo, blue, teal, green, light yellow).
const RAMP: [(f64, f64, f64); 5] =
    [(25.0, 15.0, 60.0), (45.0, 75.0, 145.0), (30.0, 145.0, 140.0), (110.0, 200.0, 95.0), (250.0, 235.0, 130.0)];

/// Bands over a set of values, lowest first.
#[derive(Debug, Clone, PartialEq)]
pub struct ContourBands {
    /// The bands' edges, `count() + 1` of them, rising.
    edges: Vec<f64>,
}

impl ContourBands {
    /// Bands from the lowest of `values` (NaN left out) up to their upper quantile; `None` when no
    /// value is a number.
    pub fn over(values: &[f64]) -> Option<Self> {
        let mut sorted: Vec<f64> = values.iter().copied().filter(|value| value.is_finite()).collect();
        sorted.sort_by(f64::total_cmp);
        let least = *sorted.first()?;
        let top = sorted[((sorted.len() - 1) as f64 * TOP_QUANTILE) as usize];
        let span = (top - least).max(1e-9);
        let edges = (0..=BAND_COUNT)
            .map(|edge| {
                let along = edge as f64 / BAND_COUNT as f64;
                least + span * along * along
            })
            .collect();
        Some(Self { edges })
    }

    /// How many bands.
    pub fn count(&self) -> usize {
        self.edges.len() - 1
    }

    /// The band `value` falls in (the first below the lowest edge, the last above the top).
    pub fn band_of(&self, value: f64) -> usize {
        self.edges[1..self.count()].partition_point(|edge| *edge <= value)
    }

    /// The lower edge of `band` (`count()` gives the top edge).
    pub fn lower_edge(&self, band: usize) -> f64 {
        self.edges[band.min(self.count())]
    }

    /// The colour of `band`: darker for lower bands.
    pub fn colour(&self, band: usize) -> RGBColor {
        let along = band as f64 / (self.count() - 1) as f64;
        let scaled = along.clamp(0.0, 1.0) * (RAMP.len() - 1) as f64;
        let index = (scaled.floor() as usize).min(RAMP.len() - 2);
        let fraction = scaled - index as f64;
        let (from, to) = (RAMP[index], RAMP[index + 1]);
        let mix = |a: f64, b: f64| (a + (b - a) * fraction).round() as u8;
        RGBColor(mix(from.0, to.0), mix(from.1, to.1), mix(from.2, to.2))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_cover_the_values_finer_near_the_lowest_and_darken_downwards() {
        let values: Vec<f64> = (0..=100).map(|step| 1.0 + f64::from(step) * 0.1).chain([f64::NAN]).collect();
        let bands = ContourBands::over(&values).unwrap();
        assert_eq!(bands.count(), BAND_COUNT);
        assert_eq!(bands.lower_edge(0), 1.0);
        assert!((bands.lower_edge(BAND_COUNT) - 10.5).abs() < 1e-9);
        assert!(bands.lower_edge(1) - bands.lower_edge(0) < bands.lower_edge(16) - bands.lower_edge(15));
        assert_eq!(bands.band_of(1.0), 0);
        assert_eq!(bands.band_of(0.0), 0);
        assert_eq!(bands.band_of(100.0), BAND_COUNT - 1);
        assert_eq!(bands.band_of(bands.lower_edge(3)), 3);
        let brightness = |colour: RGBColor| u32::from(colour.0) + u32::from(colour.1) + u32::from(colour.2);
        assert!((1..BAND_COUNT).all(|band| brightness(bands.colour(band)) > brightness(bands.colour(band - 1))));
        assert_eq!(ContourBands::over(&[f64::NAN]), None);
    }
}
