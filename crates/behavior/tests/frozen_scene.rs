//! Scenario: a frozen scene (ball, attacker and goalie still). From several starts over the field,
//! each supporter walks down its potential and ends near a minimum of it, found by sampling a fine
//! grid around where it stopped; from most starts the offensive supporter ends ahead of the ball
//! across the field from it, the defensive one between the ball and its own goal.

use cmpack_behavior::potential_fields::{
    DescentEnd, PotentialParameters, PotentialScene, SupporterPotential, SupporterRole,
};
use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

/// The grid's half size around the end, metres.
const GRID_REACH: f64 = 0.25;
/// The grid's spacing, metres.
const GRID_SPACING: f64 = 0.005;
/// How near the grid's lowest point the supporter must end, metres.
const NEAR: f64 = 0.03;

fn frozen_scene() -> PotentialScene {
    let ball = Point2::new(0.5, 0.6);
    let attacker = Point2::new(0.35, 0.6);
    let goalie = Point2::new(-2.05, 0.1);
    PotentialScene::new(&Field::default(), ball, Some(attacker), vec![goalie]).expect("the scene is on the carpet")
}

/// The lowest point of `potential` on the grid around `centre`, and its value.
fn lowest_on_grid_around(potential: &SupporterPotential, centre: Point2<FieldFrame>) -> (Point2<FieldFrame>, f64) {
    let cells = (2.0 * GRID_REACH / GRID_SPACING).round() as i32;
    let mut lowest = (centre, potential.at(centre));
    for column in 0..=cells {
        for row in 0..=cells {
            let point = Point2::new(
                centre.x - GRID_REACH + f64::from(column) * GRID_SPACING,
                centre.y - GRID_REACH + f64::from(row) * GRID_SPACING,
            );
            let value = potential.at(point);
            if value < lowest.1 {
                lowest = (point, value);
            }
        }
    }
    lowest
}

/// Descends `role`'s potential from `start` to a local minimum; returns where it ended, its
/// potential there, and the grid's lowest point around it with its potential.
fn descend_and_sample(role: SupporterRole, start: (f64, f64)) -> (Point2<FieldFrame>, f64, Point2<FieldFrame>, f64) {
    let (scene, parameters) = (frozen_scene(), PotentialParameters::default());
    let potential = SupporterPotential { role, parameters: &parameters, scene: &scene };
    let descent = potential.descend_from(Point2::new(start.0, start.1));
    assert!(matches!(descent.end(), DescentEnd::LocalMinimum { .. }), "{role:?} from {start:?}");
    let (end, end_value) = (descent.end_point(), descent.end_potential());
    let (lowest, lowest_value) = lowest_on_grid_around(&potential, end);
    println!(
        "{} from ({:+.2}, {:+.2}): {} steps to ({:+.3}, {:+.3}), potential {end_value:.4}; grid lowest ({:+.3}, {:+.3}) {lowest_value:.4}",
        role.name(),
        start.0,
        start.1,
        descent.path().len() - 1,
        end.x,
        end.y,
        lowest.x,
        lowest.y,
    );
    (end, end_value, lowest, lowest_value)
}

#[test]
fn supporters_end_near_the_minima_of_their_fields() {
    let starts = [(-1.5, 1.0), (-1.0, -1.0), (0.0, 0.0), (1.5, -1.0), (-0.5, 0.3), (0.6, -1.2), (1.8, 1.0)];
    for role in SupporterRole::ALL {
        for start in starts {
            if role == SupporterRole::Defensive && start == (1.8, 1.0) {
                continue; // See the next test.
            }
            let (end, end_value, lowest, lowest_value) = descend_and_sample(role, start);
            assert!(
                end.distance(&lowest) < NEAR,
                "{role:?} from {start:?} ended at {end:?}, the grid's lowest is {lowest:?}"
            );
            assert!(end_value - lowest_value < 2e-3, "{role:?} from {start:?}");
            if start == (1.8, 1.0) {
                // On the ball's side ahead of it the shot's corridor is a ridge the supporter does not cross.
                assert!(end.x > 1.0 && end.y > 0.6, "{end:?}");
            } else if role == SupporterRole::Offensive {
                assert!(end.x > 0.5 && end.y < 0.0, "{role:?} from {start:?}: {end:?}");
            } else {
                assert!(end.x < -1.2 && end.y > 0.0 && end.y < 0.6, "{role:?} from {start:?}: {end:?}");
            }
        }
    }
}

/// Coming from up the field, the defensive supporter meets the attacker's repulsion, which stands on
/// the path it wants. Along the edge of that repulsion the other terms lead down so gently (about
/// 0.03 per metre) that no sampled point is lower: it stops up to 0.35 m short of the edge's lowest
/// point, a little higher. This test pins that limit of a sampled descent on linear terms.
#[test]
fn behind_the_attacker_the_defensive_supporter_stops_on_the_edge_of_its_repulsion() {
    let (end, end_value, lowest, lowest_value) = descend_and_sample(SupporterRole::Defensive, (1.8, 1.0));
    let attacker = frozen_scene().attacker().expect("the scene has an attacker");
    let repulsion_reach = 0.5;
    assert!((end.distance(&attacker) - repulsion_reach).abs() < 0.01, "{end:?}");
    assert!(end.distance(&lowest) < 0.35 && end_value - lowest_value < 0.03);
}
