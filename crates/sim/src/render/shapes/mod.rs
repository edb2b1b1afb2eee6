//! The shapes a scene is made of, each intersected analytically with a pixel's ray, and their bounds.

mod ground;
mod ground_borders;
mod marker_cylinder;
mod oriented_box;
#[cfg(test)]
mod row_views;
mod sphere;
mod vertical_quad;

pub use ground::Ground;
pub use marker_cylinder::{MarkerCylinder, MarkerSection};
pub use oriented_box::{BoxAlongRow, OrientedBox, slab_entry};
pub use sphere::Sphere;
pub use vertical_quad::VerticalQuad;

use cmpack_geometry::frames::Field;
use cmpack_geometry::{Point3, Vector3};

use crate::render::{ObjectId, Surface};

/// Hits nearer than this along a ray are ignored (the lens itself), in ray-parameter units.
pub const MIN_HIT_DISTANCE: f64 = 1e-9;

/// A run of columns of one image row as a shape's test of many columns at once reads and writes
/// them: each column's offset from the image centre (as the row's rays give it) and the distance
/// its nearest hit so far is at, and for the shape's entry distances and faces; all as long.
pub struct ColumnRun<'a> {
    /// Offsets of the columns from the image centre.
    pub column_offsets: &'a [f64],
    /// Distances of the columns' nearest hits so far (infinite where there is none).
    pub nearest: &'a [f64],
    /// For the shape's entry distance in each column (infinite where it is not nearer).
    pub entries: &'a mut [f64],
    /// For the face each column's ray enters through, numbered by the shape.
    pub faces: &'a mut [u8],
}

/// A pixel's ray in the field frame: `origin + s * direction` for `s > 0`; `direction` need not be unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelRay {
    /// The lens, metres.
    pub origin: Point3<Field>,
    /// Direction.
    pub direction: Vector3<Field>,
}

impl PixelRay {
    /// The point at parameter `s`.
    pub fn at(&self, s: f64) -> Point3<Field> {
        self.origin + self.direction * s
    }
}

/// Where a ray meets a shape first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Ray parameter of the hit.
    pub distance: f64,
    /// Unit surface normal at the hit, facing the ray.
    pub normal: Vector3<Field>,
    /// The surface there.
    pub surface: Surface,
    /// The object there.
    pub object: ObjectId,
}

/// An axis-aligned box in the field frame that holds a shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Smallest corner.
    pub min: Point3<Field>,
    /// Largest corner.
    pub max: Point3<Field>,
}

impl Bounds {
    /// The eight corners.
    pub fn corners(&self) -> [Point3<Field>; 8] {
        let (a, b) = (self.min, self.max);
        [
            Point3::new(a.x, a.y, a.z),
            Point3::new(b.x, a.y, a.z),
            Point3::new(a.x, b.y, a.z),
            Point3::new(b.x, b.y, a.z),
            Point3::new(a.x, a.y, b.z),
            Point3::new(b.x, a.y, b.z),
            Point3::new(a.x, b.y, b.z),
            Point3::new(b.x, b.y, b.z),
        ]
    }
}

/// Any shape of the scene except the ground, which every ray tests first.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A wall or goal wall.
    Quad(VerticalQuad),
    /// A marker.
    Cylinder(MarkerCylinder),
    /// The ball.
    Sphere(Sphere),
    /// A part of a robot.
    Box(OrientedBox),
}

impl Shape {
    /// The first hit along `ray` nearer than `max_distance`, if any.
    pub fn intersect(&self, ray: &PixelRay, max_distance: f64) -> Option<Hit> {
        match self {
            Shape::Quad(quad) => quad.intersect(ray, max_distance),
            Shape::Cylinder(cylinder) => cylinder.intersect(ray, max_distance),
            Shape::Sphere(sphere) => sphere.intersect(ray, max_distance),
            Shape::Box(oriented_box) => oriented_box.intersect(ray, max_distance),
        }
    }

    /// The eight corners of a box that holds the shape, in [`Bounds::corners`]' order: the
    /// shape's own corners for boxes and walls, the axis-aligned box around it otherwise.
    pub fn corners(&self) -> [Point3<Field>; 8] {
        match self {
            Shape::Quad(quad) => quad.corners(),
            Shape::Cylinder(cylinder) => cylinder.bounds().corners(),
            Shape::Sphere(sphere) => sphere.bounds().corners(),
            Shape::Box(oriented_box) => oriented_box.corners(),
        }
    }
}

/// `normal` turned to face against `direction`.
fn facing(normal: Vector3<Field>, direction: &Vector3<Field>) -> Vector3<Field> {
    if normal.dot(direction) > 0.0 { -normal } else { normal }
}
