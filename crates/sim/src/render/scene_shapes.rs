//! A scene turned into shapes in the field frame (walls, goals, markers, ball, robots) and the objects they belong to.

use cmpack_field::{Field, FieldColor, GoalEnd};
use cmpack_geometry::{Point2, Point3};

use crate::render::shapes::{Ground, MarkerCylinder, MarkerSection, Shape, Sphere, VerticalQuad};
use crate::render::{ObjectKind, RobotAppearance, Scene, SceneObjects, Surface, Team, fixed_ids};

/// Everything a ray can hit in one scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneShapes {
    /// The ground plane, tested by every ray.
    pub ground: Ground,
    /// All other shapes.
    pub shapes: Vec<Shape>,
    /// The objects the shapes belong to.
    pub objects: SceneObjects,
}

impl SceneShapes {
    /// The shapes of `scene`, with other robots drawn as `appearance` says.
    pub fn new(scene: &Scene, appearance: &RobotAppearance) -> Self {
        let field = scene.field();
        let mut objects = SceneObjects::with_field_surfaces();
        let mut shapes = Vec::new();
        add_walls(field, &mut shapes);
        add_goals(field, &mut shapes, &mut objects);
        add_markers(field, &mut shapes, &mut objects);
        if let Some(ball) = scene.ball_in_field() {
            let radius = field.ball.radius();
            let centre = ball.with_z(radius);
            let id = objects.add("ball", ObjectKind::Ball, FieldColor::Orange, Some(centre));
            shapes.push(Shape::Sphere(Sphere::new(centre, radius, Surface::Orange, id)));
        }
        for (index, robot) in scene.robots().iter().enumerate() {
            let (uniform, class) = match robot.team {
                Team::Red => (Surface::Red, FieldColor::Red),
                Team::Blue => (Surface::Blue, FieldColor::Blue),
            };
            let point = Some(robot.robot_to_field.origin().with_z(0.0));
            let body_id = objects.add(
                &format!("robot {index}"),
                ObjectKind::RobotBody { robot: index },
                FieldColor::Background,
                point,
            );
            let uniform_id =
                objects.add(&format!("robot {index} uniform"), ObjectKind::RobotUniform { robot: index }, class, point);
            let boxes = appearance.boxes(&robot.robot_to_field, uniform, body_id, uniform_id);
            shapes.extend(boxes.into_iter().map(Shape::Box));
        }
        SceneShapes { ground: Ground::new(field), shapes, objects }
    }
}

fn add_walls(field: &Field, shapes: &mut Vec<Shape>) {
    let (half_length, half_width, cut) = (field.half_length(), field.half_width(), field.carpet.corner_cut);
    let half_goal = field.goals.width / 2.0;
    let mut segments = Vec::new();
    for side in [1.0, -1.0] {
        segments.push((
            Point2::new(-(half_length - cut), side * half_width),
            Point2::new(half_length - cut, side * half_width),
        ));
        for end in [1.0, -1.0] {
            segments.push((
                Point2::new(end * (half_length - cut), side * half_width),
                Point2::new(end * half_length, side * (half_width - cut)),
            ));
            segments.push((
                Point2::new(end * half_length, side * half_goal),
                Point2::new(end * half_length, side * (half_width - cut)),
            ));
        }
    }
    for (start, end) in segments {
        if (end - start).norm() > 1e-9 {
            shapes.push(Shape::Quad(VerticalQuad::new(
                start,
                end,
                0.0,
                field.walls.height,
                Surface::Wall,
                fixed_ids::WALLS,
            )));
        }
    }
}

fn add_goals(field: &Field, shapes: &mut Vec<Shape>, objects: &mut SceneObjects) {
    let (front, height, half_width) = (field.half_length(), field.goals.height, field.goals.width / 2.0);
    let back = front + field.goals.depth;
    for end in GoalEnd::BOTH {
        let sign = end.x_sign();
        let class = field.goal_colour(end);
        let mouth_centre = Point3::new(sign * front, 0.0, height / 2.0);
        let id = objects.add(&format!("{} goal", end.name()), ObjectKind::Goal { end }, class, Some(mouth_centre));
        let corner = |x: f64, y: f64| Point2::new(sign * x, y);
        let walls = [
            (corner(back, -half_width), corner(back, half_width)),
            (corner(front, half_width), corner(back, half_width)),
            (corner(front, -half_width), corner(back, -half_width)),
        ];
        for (start, finish) in walls {
            shapes.push(Shape::Quad(VerticalQuad::new(start, finish, 0.0, height, Surface::painted(class), id)));
        }
    }
}

fn add_markers(field: &Field, shapes: &mut Vec<Shape>, objects: &mut SceneObjects) {
    let marker_shape = &field.marker_shape;
    let base_top = marker_shape.base_top_height();
    let band_top = base_top + marker_shape.band_height;
    for (index, marker) in field.markers.iter().enumerate() {
        let at = |height: f64| Some(Point3::new(marker.x, marker.y, height));
        let base = objects.add(
            &format!("marker {} base", marker.name),
            ObjectKind::MarkerBase { marker: index },
            FieldColor::White,
            at(base_top / 2.0),
        );
        let lower = objects.add(
            &format!("marker {} bottom band", marker.name),
            ObjectKind::MarkerBand { marker: index, top: false },
            marker.bottom,
            at((base_top + band_top) / 2.0),
        );
        let upper = objects.add(
            &format!("marker {} top band", marker.name),
            ObjectKind::MarkerBand { marker: index, top: true },
            marker.top,
            at((band_top + marker_shape.top_height) / 2.0),
        );
        let sections = [
            MarkerSection { from_height: 0.0, surface: Surface::MarkerBase, object: base },
            MarkerSection { from_height: base_top, surface: Surface::painted(marker.bottom), object: lower },
            MarkerSection { from_height: band_top, surface: Surface::painted(marker.top), object: upper },
        ];
        let axis = Point2::new(marker.x, marker.y);
        shapes.push(Shape::Cylinder(MarkerCylinder::new(axis, marker_shape.radius, marker_shape.top_height, sections)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{RobotPlacement, Viewer};
    use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
    use cmpack_geometry::Isometry2;

    #[test]
    fn the_default_field_has_ten_walls_six_goal_walls_six_markers_and_their_objects() {
        let posture = BodyPosture::default();
        let head = HeadAngles::level(&posture, &HeadGeometry::default()).unwrap();
        let viewer = Viewer { robot_to_field: Isometry2::identity(), posture, head };
        let robots = vec![RobotPlacement { team: Team::Blue, robot_to_field: Isometry2::new(1.0, 0.0, 0.0) }];
        let scene =
            Scene::new(Field::default(), HeadGeometry::default(), viewer, Some(Point2::new(0.5, 0.0)), robots).unwrap();
        let built = SceneShapes::new(&scene, &RobotAppearance::default());
        let count = |wanted: fn(&Shape) -> bool| built.shapes.iter().filter(|shape| wanted(shape)).count();
        assert_eq!(count(|shape| matches!(shape, Shape::Quad(_))), 16);
        assert_eq!(count(|shape| matches!(shape, Shape::Cylinder(_))), 6);
        assert_eq!(count(|shape| matches!(shape, Shape::Sphere(_))), 1);
        assert_eq!(count(|shape| matches!(shape, Shape::Box(_))), 12);
        // 5 fixed + 2 goals + 18 marker parts + ball + robot body and uniform.
        assert_eq!(built.objects.len(), 5 + 2 + 18 + 1 + 2);
    }
}
