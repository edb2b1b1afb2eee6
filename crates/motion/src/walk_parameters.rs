//! The 51 numbers of a gait (the CMPack'02 report's walk parameters): per leg a neutral point,
//! lift and set-down velocities and lift and set-down times (4 x 11), plus 7 for the body.
//! Crawl, trot and pace are parameter sets, not code paths.

use std::path::Path;

use cmpack_aibo::Leg;
use cmpack_config::{InvalidField, TomlFileError, parse_validated_toml, read_validated_toml_file};
use serde::{Deserialize, Serialize};

/// One leg's 11 walk parameters. Positions are in the walk frame (origin on the ground under the
/// body centre, x forward, y left, z up); velocities are relative to the ground, in that frame's axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegWalkParameters {
    /// Where the paw passes at the set phase of its stance, metres; z is its height on the ground (0 on flat carpet).
    pub neutral: [f64; 3],
    /// The paw's velocity relative to the ground as it lifts off, m/s (z >= 0).
    pub lift_velocity: [f64; 3],
    /// The paw's velocity relative to the ground as it sets down, m/s (z <= 0).
    pub set_down_velocity: [f64; 3],
    /// Phase of the walk cycle at which the paw lifts, as a fraction of the period in [0, 1).
    pub lift_time: f64,
    /// Phase at which it sets down again, in [0, 1) (before `lift_time` when the air phase wraps).
    pub set_down_time: f64,
}

/// A gait: the four legs' parameters (in the order `lf, rf, lh, rh`) and the body's seven.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkParameters {
    /// Length of one walk cycle, seconds.
    pub period: f64,
    /// Height of the body centre above the ground, metres.
    pub body_height: f64,
    /// Body pitch, radians, positive nose down.
    pub body_angle: f64,
    /// Amplitude of the body's vertical bob at twice the cycle frequency, metres.
    pub hop_amplitude: f64,
    /// Amplitude of the body's sideways sway at the cycle frequency, metres.
    pub sway_amplitude: f64,
    /// Height above the ground of the front paws' air path at its top, metres.
    pub front_z_lift_bound: f64,
    /// Height above the ground of the hind paws' air path at its top, metres.
    pub back_z_lift_bound: f64,
    /// Left front leg.
    pub lf: LegWalkParameters,
    /// Right front leg.
    pub rf: LegWalkParameters,
    /// Left hind leg.
    pub lh: LegWalkParameters,
    /// Right hind leg.
    pub rh: LegWalkParameters,
}

/// The parameter sets shipped in `crates/motion/params/`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BuiltinGait {
    /// One leg in the air at a time.
    Crawl,
    /// Diagonal pairs together: the default.
    Trot,
    /// Same-side pairs together.
    Pace,
    /// A trot tuned for turning on the spot at high rates.
    LargeRotation,
}

impl BuiltinGait {
    /// Every shipped set.
    pub const ALL: [BuiltinGait; 4] =
        [BuiltinGait::Crawl, BuiltinGait::Trot, BuiltinGait::Pace, BuiltinGait::LargeRotation];

    /// The set's name (its file is `params/<name>.toml`).
    pub fn name(self) -> &'static str {
        match self {
            BuiltinGait::Crawl => "crawl",
            BuiltinGait::Trot => "trot",
            BuiltinGait::Pace => "pace",
            BuiltinGait::LargeRotation => "large_rotation",
        }
    }

    /// The set named `name`, if shipped.
    pub fn from_name(name: &str) -> Option<BuiltinGait> {
        BuiltinGait::ALL.into_iter().find(|gait| gait.name() == name)
    }

    fn file_text(self) -> &'static str {
        match self {
            BuiltinGait::Crawl => include_str!("../params/crawl.toml"),
            BuiltinGait::Trot => include_str!("../params/trot.toml"),
            BuiltinGait::Pace => include_str!("../params/pace.toml"),
            BuiltinGait::LargeRotation => include_str!("../params/large_rotation.toml"),
        }
    }
}

impl WalkParameters {
    /// A shipped parameter set (its file is checked by this crate's tests).
    pub fn builtin(gait: BuiltinGait) -> WalkParameters {
        let path = format!("params/{}.toml", gait.name());
        match parse_validated_toml(gait.file_text(), Path::new(&path), WalkParameters::validate) {
            Ok(parameters) => parameters,
            Err(error) => unreachable!("the shipped parameter file is tested to load: {error}"),
        }
    }

    /// Reads a complete parameter set from a TOML file (all 51 numbers; unknown keys are errors).
    pub fn from_toml_file(path: &Path) -> Result<WalkParameters, TomlFileError> {
        read_validated_toml_file(path, WalkParameters::validate)
    }

    /// One leg's parameters.
    pub fn leg(&self, leg: Leg) -> &LegWalkParameters {
        match leg {
            Leg::Lf => &self.lf,
            Leg::Rf => &self.rf,
            Leg::Lh => &self.lh,
            Leg::Rh => &self.rh,
        }
    }

    /// The legs' parameters, ordered like [`Leg::ALL`].
    pub fn legs(&self) -> [&LegWalkParameters; 4] {
        [&self.lf, &self.rf, &self.lh, &self.rh]
    }

    /// The top of the air path above the ground for `leg`, metres.
    pub fn z_lift_bound(&self, leg: Leg) -> f64 {
        if leg.is_front() { self.front_z_lift_bound } else { self.back_z_lift_bound }
    }

    /// Fraction of the cycle `leg` spends in the air.
    pub fn air_fraction(&self, leg: Leg) -> f64 {
        let parameters = self.leg(leg);
        (parameters.set_down_time - parameters.lift_time).rem_euclid(1.0)
    }

    /// Every number blended: `self` at `fraction = 0`, `other` at 1.
    pub fn blend(&self, other: &WalkParameters, fraction: f64) -> WalkParameters {
        let mix = |from: f64, to: f64| from + (to - from) * fraction;
        let mix3 = |from: [f64; 3], to: [f64; 3]| std::array::from_fn(|axis| mix(from[axis], to[axis]));
        let mix_phase =
            |from: f64, to: f64| (from + ((to - from + 0.5).rem_euclid(1.0) - 0.5) * fraction).rem_euclid(1.0);
        let mix_leg = |from: &LegWalkParameters, to: &LegWalkParameters| LegWalkParameters {
            neutral: mix3(from.neutral, to.neutral),
            lift_velocity: mix3(from.lift_velocity, to.lift_velocity),
            set_down_velocity: mix3(from.set_down_velocity, to.set_down_velocity),
            lift_time: mix_phase(from.lift_time, to.lift_time),
            set_down_time: mix_phase(from.set_down_time, to.set_down_time),
        };
        WalkParameters {
            period: mix(self.period, other.period),
            body_height: mix(self.body_height, other.body_height),
            body_angle: mix(self.body_angle, other.body_angle),
            hop_amplitude: mix(self.hop_amplitude, other.hop_amplitude),
            sway_amplitude: mix(self.sway_amplitude, other.sway_amplitude),
            front_z_lift_bound: mix(self.front_z_lift_bound, other.front_z_lift_bound),
            back_z_lift_bound: mix(self.back_z_lift_bound, other.back_z_lift_bound),
            lf: mix_leg(&self.lf, &other.lf),
            rf: mix_leg(&self.rf, &other.rf),
            lh: mix_leg(&self.lh, &other.lh),
            rh: mix_leg(&self.rh, &other.rh),
        }
    }

    /// Checks every value's range; the error names the field.
    pub fn validate(&self) -> Result<(), InvalidField> {
        let positive = |field: &str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(InvalidField::new(field, "must be a positive number"))
            }
        };
        let finite = |field: &str, value: f64| {
            if value.is_finite() { Ok(()) } else { Err(InvalidField::new(field, "must be a finite number")) }
        };
        positive("period", self.period)?;
        positive("body_height", self.body_height)?;
        finite("body_angle", self.body_angle)?;
        finite("hop_amplitude", self.hop_amplitude)?;
        finite("sway_amplitude", self.sway_amplitude)?;
        positive("front_z_lift_bound", self.front_z_lift_bound)?;
        positive("back_z_lift_bound", self.back_z_lift_bound)?;
        for leg in Leg::ALL {
            let parameters = self.leg(leg);
            let field = |key: &str| format!("{}.{key}", leg.name());
            for (key, vector) in [
                ("neutral", parameters.neutral),
                ("lift_velocity", parameters.lift_velocity),
                ("set_down_velocity", parameters.set_down_velocity),
            ] {
                if !vector.iter().all(|value| value.is_finite()) {
                    return Err(InvalidField::new(field(key), "must hold three finite numbers"));
                }
            }
            if parameters.neutral[2] < 0.0 {
                return Err(InvalidField::new(field("neutral"), "z (height on the ground) must not be negative"));
            }
            if parameters.lift_velocity[2] < 0.0 {
                return Err(InvalidField::new(field("lift_velocity"), "z must not be negative (a paw lifts upwards)"));
            }
            if parameters.set_down_velocity[2] > 0.0 {
                return Err(InvalidField::new(
                    field("set_down_velocity"),
                    "z must not be positive (a paw sets down downwards)",
                ));
            }
            for (key, phase) in [("lift_time", parameters.lift_time), ("set_down_time", parameters.set_down_time)] {
                if !(0.0..1.0).contains(&phase) {
                    return Err(InvalidField::new(field(key), "must be a fraction of the period in [0, 1)"));
                }
            }
            if self.air_fraction(leg) == 0.0 {
                return Err(InvalidField::new(field("set_down_time"), "must differ from lift_time"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_set_loads_and_has_the_gait_it_names() {
        for gait in BuiltinGait::ALL {
            WalkParameters::builtin(gait).validate().unwrap();
        }
        let trot = WalkParameters::builtin(BuiltinGait::Trot);
        assert_eq!(trot.lf.lift_time, trot.rh.lift_time, "trot moves diagonal pairs together");
        let pace = WalkParameters::builtin(BuiltinGait::Pace);
        assert_eq!(pace.lf.lift_time, pace.lh.lift_time, "pace moves same-side pairs together");
        let crawl = WalkParameters::builtin(BuiltinGait::Crawl);
        assert!(Leg::ALL.iter().all(|&leg| crawl.air_fraction(leg) < 0.25), "crawl lifts one leg at a time");
    }

    #[test]
    fn the_camera_chain_default_posture_is_the_trot_stance() {
        let trot = WalkParameters::builtin(BuiltinGait::Trot);
        assert_eq!(trot.body_height, cmpack_aibo::DEFAULT_STANCE_BODY_HEIGHT);
        assert_eq!(trot.body_angle, cmpack_aibo::DEFAULT_STANCE_BODY_ANGLE);
    }

    #[test]
    fn a_bad_value_is_reported_at_its_line() {
        let text = include_str!("../params/trot.toml").replace("lift_time = 0.5", "lift_time = 1.5");
        let error =
            parse_validated_toml(&text, Path::new("bad.toml"), WalkParameters::validate).unwrap_err().to_string();
        let line = text.lines().position(|line| line.contains("lift_time = 1.5")).unwrap() + 1;
        assert!(error.starts_with(&format!("bad.toml:{line}: ")) && error.contains("lift_time"), "{error}");
    }

    #[test]
    fn an_unknown_key_is_an_error_naming_it() {
        let text = format!("{}\nbody_hieght = 0.1\n", include_str!("../params/trot.toml"));
        let error =
            parse_validated_toml(&text, Path::new("bad.toml"), WalkParameters::validate).unwrap_err().to_string();
        assert!(error.contains("bad.toml") && error.contains("body_hieght") && error.contains("line"), "{error}");
    }

    #[test]
    fn blending_takes_phases_the_short_way_round() {
        let mut from = WalkParameters::builtin(BuiltinGait::Trot);
        let mut to = from;
        from.lf.lift_time = 0.95;
        to.lf.lift_time = 0.05;
        let halfway = from.blend(&to, 0.5);
        assert!(halfway.lf.lift_time < 1e-9 || halfway.lf.lift_time > 1.0 - 1e-9, "{}", halfway.lf.lift_time);
    }
}
