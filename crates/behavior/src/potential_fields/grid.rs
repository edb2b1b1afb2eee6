//! A potential sampled at the centres of a regular grid of cells over the carpet, for pictures.

use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// Values at cell centres, row by row from the lowest y, each row from the lowest x; NaN off the carpet.
#[derive(Debug, Clone, PartialEq)]
pub struct PotentialGrid {
    /// The centre of the first cell, field frame, metres.
    pub first_centre: (f64, f64),
    /// The cells' side, metres.
    pub spacing: f64,
    /// Cells in a row.
    pub columns: usize,
    /// The values, `columns` a row.
    pub values: Vec<f64>,
}

impl PotentialGrid {
    /// Samples `potential` over `field`'s carpet in cells of `spacing` metres.
    pub fn sample(field: &Field, spacing: f64, potential: impl Fn(Point2<FieldFrame>) -> f64) -> Self {
        // Enough cells to cover the carpet; the tolerance keeps a rounding error from adding a row.
        let cells_over = |length: f64| ((length / spacing - 1e-9).ceil() as usize).max(1);
        let (columns, rows) = (cells_over(field.carpet.length), cells_over(field.carpet.width));
        let first_centre = (-field.half_length() + spacing / 2.0, -field.half_width() + spacing / 2.0);
        let mut grid = Self { first_centre, spacing, columns, values: Vec::with_capacity(columns * rows) };
        for index in 0..columns * rows {
            let (x, y) = grid.centre(index);
            grid.values.push(if field.contains(x, y) { potential(Point2::new(x, y)) } else { f64::NAN });
        }
        grid
    }

    /// The centre of the cell at `index`, field frame, metres.
    pub fn centre(&self, index: usize) -> (f64, f64) {
        let (column, row) = (index % self.columns, index / self.columns);
        (self.first_centre.0 + column as f64 * self.spacing, self.first_centre.1 + row as f64 * self.spacing)
    }

    /// The cell with the lowest value: its centre and the value.
    pub fn lowest(&self) -> Option<((f64, f64), f64)> {
        let (index, value) = self
            .values
            .iter()
            .enumerate()
            .filter(|(_, value)| value.is_finite())
            .min_by(|(_, one), (_, other)| one.total_cmp(other))?;
        Some((self.centre(index), *value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_the_carpet_only_and_finds_its_lowest_cell() {
        let field = Field::default();
        let grid = PotentialGrid::sample(&field, 0.1, |point| point.distance(&Point2::new(1.0, -0.5)));
        assert_eq!(grid.columns, 44);
        assert_eq!(grid.values.len(), 44 * 29);
        assert!(grid.values[0].is_nan(), "the corner cell is off the cut corner");
        let ((x, y), value) = grid.lowest().unwrap();
        assert!((x - 0.95).abs() < 1e-9 || (x - 1.05).abs() < 1e-9, "{x}");
        assert!((y + 0.5).abs() < 1e-9, "{y}");
        assert!((value - 0.05).abs() < 1e-9);
    }
}
