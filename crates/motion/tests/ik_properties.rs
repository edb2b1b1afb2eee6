//! The IK's must-show properties over the whole workspace of every leg.

use cmpack_aibo::{Leg, LegGeometry};
use cmpack_motion::{LegAngles, LegKinematics};
use nalgebra::Vector3;
use proptest::prelude::*;

/// FK(IK(p)) must land within this of p, metres (the 0.1 mm).
const POSITION_TOLERANCE: f64 = 1e-4;
/// IK(FK(angles)) must return the angles within this, radians.
const ANGLE_TOLERANCE: f64 = 1e-6;

fn leg_strategy() -> impl Strategy<Value = Leg> {
    prop::sample::select(Leg::ALL.to_vec())
}

/// Angles spread over each joint's whole range (fractions of the range).
fn angles_within_limits(kinematics: &LegKinematics, fractions: [f64; 3]) -> LegAngles {
    let limits = kinematics.limits();
    LegAngles::from_array(std::array::from_fn(|joint| {
        limits[joint].min + (limits[joint].max - limits[joint].min) * fractions[joint]
    }))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    #[test]
    fn fk_of_ik_returns_the_target(
        leg in leg_strategy(),
        fractions in prop::array::uniform3(0.0f64..=1.0),
        near_fractions in prop::array::uniform3(0.0f64..=1.0),
    ) {
        let kinematics = LegKinematics::new(leg, &LegGeometry::default());
        let target = kinematics.paw_in_body(angles_within_limits(&kinematics, fractions));
        let near = angles_within_limits(&kinematics, near_fractions);
        let solved = kinematics.inverse(target, near).map_err(|error| TestCaseError::fail(error.to_string()))?;
        let reached = kinematics.paw_in_body(solved);
        prop_assert!((reached - target).norm() < POSITION_TOLERANCE, "{target:?} -> {solved:?} -> {reached:?}");
    }

    #[test]
    fn ik_of_fk_returns_the_angles_when_the_solution_is_unique(
        leg in leg_strategy(),
        fractions in prop::array::uniform3(0.0f64..=1.0),
    ) {
        let kinematics = LegKinematics::new(leg, &LegGeometry::default());
        let angles = angles_within_limits(&kinematics, fractions);
        let target = kinematics.paw_in_body(angles);
        let solutions = kinematics.solutions(target).map_err(|error| TestCaseError::fail(error.to_string()))?;
        let from_rest = kinematics.inverse(target, LegAngles::default()).unwrap();
        if solutions.len() == 1 {
            prop_assert!(from_rest.squared_distance(angles).sqrt() < ANGLE_TOLERANCE, "{angles:?} -> {from_rest:?}");
        }
        prop_assert!(solutions.iter().any(|solution| solution.squared_distance(angles).sqrt() < ANGLE_TOLERANCE));
        let from_itself = kinematics.inverse(target, angles).unwrap();
        prop_assert!(from_itself.squared_distance(angles).sqrt() < ANGLE_TOLERANCE, "{angles:?} -> {from_itself:?}");
    }

    #[test]
    fn every_output_is_within_the_joint_limits(
        leg in leg_strategy(),
        target in prop::array::uniform3(-0.25f64..0.25),
    ) {
        let kinematics = LegKinematics::new(leg, &LegGeometry::default());
        let target = Vector3::from(target);
        if let Ok(solutions) = kinematics.solutions(target) {
            for solution in solutions {
                prop_assert!(kinematics.within_limits(solution), "{solution:?}");
                prop_assert!((kinematics.paw_in_body(solution) - target).norm() < POSITION_TOLERANCE);
            }
        }
        if let Ok(solution) = kinematics.inverse(target, LegAngles::default()) {
            prop_assert!(kinematics.within_limits(solution), "{solution:?}");
        }
    }
}

#[test]
fn straight_leg_points_along_the_limb_vectors() {
    let geometry = LegGeometry::default();
    for leg in Leg::ALL {
        let kinematics = LegKinematics::new(leg, &geometry);
        let vectors = geometry.vectors(leg);
        let paw = kinematics.paw_in_body(LegAngles::default());
        assert!((paw - (vectors.shoulder + vectors.upper + vectors.lower)).norm() < 1e-12, "{leg:?}");
    }
}

#[test]
fn mirrored_legs_move_alike_under_the_same_angles() {
    let geometry = LegGeometry::default();
    let angles = LegAngles { rotator: 0.3, shoulder: 0.4, knee: 0.9 };
    let left = LegKinematics::new(Leg::Lf, &geometry).paw_in_body(angles);
    let right = LegKinematics::new(Leg::Rf, &geometry).paw_in_body(angles);
    assert!((left - Vector3::new(right.x, -right.y, right.z)).norm() < 1e-12);
    assert!(left.y > geometry.left_front_shoulder[1], "a positive shoulder angle swings the leg outwards");
}

#[test]
fn unreachable_targets_are_errors_that_say_why() {
    let kinematics = LegKinematics::new(Leg::Lh, &LegGeometry::default());
    let far = kinematics.inverse(Vector3::new(0.0, 0.0, -1.0), LegAngles::default()).unwrap_err().to_string();
    assert!(far.contains("lh") && far.contains("reach"), "{far}");
    let not_finite = kinematics.inverse(Vector3::new(f64::NAN, 0.0, 0.0), LegAngles::default()).unwrap_err();
    assert!(not_finite.to_string().contains("not finite"), "{not_finite}");
    let inside_body = kinematics.inverse(Vector3::new(-0.0595, -0.02, -0.10), LegAngles::default()).unwrap_err();
    assert!(inside_body.to_string().contains("limits"), "{inside_body}");
}
