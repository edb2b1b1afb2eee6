//! The vignetting factor on Y at every pixel, worked out once per image size: `1 - vignetting * r^2`
//! at the pixel's centre, with `r^2 = (h^2 + v^2) / 2` (`h` and `v` from -1 to 1 across the image,
//! so `r = 1` at a corner).

use crate::render::CameraEffects;

/// The factors, row by row.
#[derive(Debug, Clone)]
pub struct VignettingTable {
    effects: CameraEffects,
    width: usize,
    factors: Vec<f32>,
}

impl VignettingTable {
    /// An empty table for `effects`' vignetting; [`Self::fit`] fills it.
    pub fn new(effects: &CameraEffects) -> Self {
        Self { effects: *effects, width: 0, factors: Vec::new() }
    }

    /// Makes the table fit a `width` x `height` image (does nothing when it already does).
    pub fn fit(&mut self, width: u32, height: u32) {
        if self.width == width as usize && self.factors.len() == (width * height) as usize {
            return;
        }
        let squared_position = |index: u32, count: u32| {
            let centre = f64::from(count) / 2.0;
            ((f64::from(index) + 0.5 - centre) / centre).powi(2)
        };
        self.width = width as usize;
        self.factors = (0..height)
            .flat_map(|y| (0..width).map(move |x| (squared_position(x, width) + squared_position(y, height)) / 2.0))
            .map(|radius_squared| self.effects.vignetting_factor(radius_squared as f32))
            .collect();
    }

    /// The factors of row `y`, column by column.
    pub fn row(&self, y: u32) -> &[f32] {
        let start = y as usize * self.width;
        &self.factors[start..start + self.width]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centre_keeps_its_light_and_the_corners_lose_the_most() {
        let effects = CameraEffects::default();
        let mut table = VignettingTable::new(&effects);
        table.fit(4, 2);
        let top = table.row(0);
        assert!(top[0] == top[3] && top[1] == top[2] && top[0] < top[1] && top == table.row(1));
        // The corner pixel's centre is at h = -3/4, v = -1/2.
        assert!((top[0] - effects.vignetting_factor((0.5625 + 0.25) / 2.0)).abs() < 1e-6);
        let mut clean = VignettingTable::new(&CameraEffects::clean());
        clean.fit(4, 2);
        assert!(clean.row(1).iter().all(|&factor| factor == 1.0));
    }
}
