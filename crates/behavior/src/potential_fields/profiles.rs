//! The two linear shapes the report's terms are made of.

/// `max(0, base - slope * distance)`: `base` at distance zero, falling linearly to zero at
/// `base / slope` and zero beyond (Eqs. 2 and 4). A negative distance (inside what repels) rises above `base`.
pub fn linear_fall_off(base: f64, slope: f64, distance: f64) -> f64 {
    (base - slope * distance).max(0.0)
}

/// `|equilibrium - distance| * slope`: zero at the equilibrium distance, rising linearly on both
/// sides of it (Eqs. 3 and 7).
pub fn equilibrium_well(equilibrium: f64, slope: f64, distance: f64) -> f64 {
    (equilibrium - distance).abs() * slope
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fall_off_is_linear_and_bounded_at_zero() {
        assert_eq!(linear_fall_off(1.0, 4.0, 0.0), 1.0);
        assert!((linear_fall_off(1.0, 4.0, 0.1) - 0.6).abs() < 1e-12);
        assert_eq!(linear_fall_off(1.0, 4.0, 0.25), 0.0);
        assert_eq!(linear_fall_off(1.0, 4.0, 3.0), 0.0);
        assert!((linear_fall_off(1.0, 4.0, -0.1) - 1.4).abs() < 1e-12);
    }

    #[test]
    fn the_well_is_zero_at_its_equilibrium_and_rises_both_ways() {
        assert_eq!(equilibrium_well(0.8, 2.0, 0.8), 0.0);
        assert!((equilibrium_well(0.8, 2.0, 0.3) - 1.0).abs() < 1e-12);
        assert!((equilibrium_well(0.8, 2.0, 1.3) - 1.0).abs() < 1e-12);
    }
}
