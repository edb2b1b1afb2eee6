//! The range checks parameter files share, each naming the field it refuses.

use crate::InvalidField;

/// `value` must be a finite number greater than zero.
pub fn positive(field: &str, value: f64) -> Result<(), InvalidField> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(InvalidField::new(field, format!("{value} must be positive and finite")))
    }
}

/// `value` must be a finite number, zero or more.
pub fn non_negative(field: &str, value: f64) -> Result<(), InvalidField> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(InvalidField::new(field, format!("{value} must be zero or more, and finite")))
    }
}

/// `value` must be a finite number.
pub fn finite(field: &str, value: f64) -> Result<(), InvalidField> {
    if value.is_finite() { Ok(()) } else { Err(InvalidField::new(field, format!("{value} must be a finite number"))) }
}

/// `value` must be a fraction in `[0, 1]`.
pub fn fraction(field: &str, value: f64) -> Result<(), InvalidField> {
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(InvalidField::new(field, format!("{value} must be a fraction in [0, 1]")))
    }
}

/// `range` must be two finite distances, the first less than the second.
pub fn ordered_pair(field: &str, range: [f64; 2]) -> Result<(), InvalidField> {
    let [near, far] = range;
    if near.is_finite() && far.is_finite() && near < far {
        Ok(())
    } else {
        Err(InvalidField::new(field, format!("[{near}, {far}] must be two distances in order")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_check_refuses_what_it_says_and_names_the_field() {
        assert!(positive("a", 1.0).is_ok() && positive("a", 0.0).is_err() && positive("a", f64::INFINITY).is_err());
        assert!(non_negative("b", 0.0).is_ok() && non_negative("b", -1e-9).is_err());
        assert!(fraction("c", 1.0).is_ok() && fraction("c", f64::NAN).is_err());
        assert!(ordered_pair("d", [0.1, 0.2]).is_ok() && ordered_pair("d", [0.2, 0.2]).is_err());
        assert_eq!(ordered_pair("d", [0.3, f64::NAN]).unwrap_err().field, "d");
        assert!(finite("d", -3.0).is_ok() && finite("d", f64::NAN).unwrap_err().field == "d");
        let error = positive("motion.forward", -2.0).unwrap_err();
        assert_eq!(error.field, "motion.forward");
        assert!(error.message.contains("-2"), "{}", error.message);
    }
}
