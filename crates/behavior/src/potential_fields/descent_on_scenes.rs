//! Property tests of the descent over random scenes, both roles: the potential never rises along
//! the path, and where a descent ends at a local minimum no sampled neighbour is lower.

use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;
use proptest::prelude::*;

use super::descent::sampling_directions;
use super::{DescentEnd, PotentialParameters, PotentialScene, SupporterPotential, SupporterRole};

/// A point on the default carpet, inside its corner cuts.
fn on_the_carpet() -> impl Strategy<Value = Point2<FieldFrame>> {
    (-2.2..2.2f64, -1.45..1.45f64)
        .prop_filter_map("on the carpet", |(x, y)| Field::default().contains(x, y).then(|| Point2::new(x, y)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn the_descent_only_goes_down_and_ends_where_no_neighbour_is_lower(
        ball in on_the_carpet(),
        attacker in proptest::option::of(on_the_carpet()),
        teammates in proptest::collection::vec(on_the_carpet(), 0..3),
        start in on_the_carpet(),
        offensive in any::<bool>(),
    ) {
        let scene = PotentialScene::new(&Field::default(), ball, attacker, teammates).unwrap();
        let parameters = PotentialParameters::default();
        let role = if offensive { SupporterRole::Offensive } else { SupporterRole::Defensive };
        let potential = SupporterPotential { role, parameters: &parameters, scene: &scene };
        let descent = potential.descend_from(start);
        prop_assert!(descent.potentials().windows(2).all(|pair| pair[1] < pair[0]));
        for (point, value) in descent.path().iter().zip(descent.potentials()) {
            prop_assert_eq!(potential.at(*point), *value);
        }
        let DescentEnd::LocalMinimum { step } = descent.end() else {
            return Err(TestCaseError::fail("the descent ran out of iterations"));
        };
        let end = descent.end_point();
        for direction in sampling_directions(parameters.descent.directions) {
            prop_assert!(potential.at(end + direction * step) >= descent.end_potential());
        }
    }
}
