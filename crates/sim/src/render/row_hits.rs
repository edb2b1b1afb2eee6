//! The nearest hit so far at each pixel of one image row: first the ground (or the sky, where the
//! ray rises), then each shape over the columns where it may be seen; a shape takes a pixel from
//! the ground wherever it is hit, and from another shape only where it is strictly nearer, so
//! shapes added in shape order give the same picture as testing them all at every pixel.

use std::ops::{Range, RangeInclusive};

use cmpack_geometry::Vector3;
use cmpack_geometry::frames::Field;

use crate::render::pixel_rays::RowRays;
use crate::render::shapes::{ColumnRun, Ground, Hit, Shape};
use crate::render::surface_shading::SurfaceShading;
use crate::render::{ObjectId, Surface, fixed_ids};

/// What a run of ground or sky pixels shows (their distance is infinite: every shape stands on or
/// above the ground, so a ray that meets one meets it before the ground).
#[derive(Debug, Clone, Copy, PartialEq)]
struct FarHit {
    /// The surface's colour there (Y, U, V), before the lens and the sensor.
    colour: [f32; 3],
    /// The surface's colour class index.
    class: u8,
    /// The object.
    object: ObjectId,
}

/// One row's hits, each of their parts in a list of its own, column by column (so that the camera
/// effects pass reads each channel's colours as one run, in vectors); reused from row to row.
#[derive(Debug, Clone, Default)]
pub struct RowHits {
    /// Ray parameter of the nearest shape's hit; infinite for the ground and the sky.
    distances: Vec<f64>,
    colours: [Vec<f32>; 3],
    classes: Vec<u8>,
    objects: Vec<ObjectId>,
    /// Each column's offset from the image centre, as the rows' rays give it.
    column_offsets: Vec<f64>,
    /// The image centre's column those offsets were worked out for.
    offsets_centre: Option<f64>,
    /// When set, classes and objects are not written (a frame drawn without its labels).
    colours_only: bool,
    /// Scratch for a shape's entry distances and faces along the row.
    entries: Vec<f64>,
    faces: Vec<u8>,
}

impl RowHits {
    /// Starts a row of `width` pixels with what its rays meet on the ground, or the sky. The row's
    /// ground points lie on one line of the field: one point's surface serves the run of pixels
    /// up to where that line meets a border between surfaces.
    pub fn start_with_ground(&mut self, width: u32, rays: &RowRays, ground: &Ground, shading: &SurfaceShading) {
        let sky = FarHit {
            colour: shading.colour(Surface::Sky, &Vector3::z_axis()),
            class: Surface::Sky.class().index(),
            object: fixed_ids::SKY,
        };
        let (origin, ground_direction) = (rays.origin, rays.ground_direction());
        let falling = rays.falling_columns(width);
        self.resize(width as usize);
        self.distances.fill(f64::INFINITY);
        // Every row of a view, and every view of a camera, has the same offsets.
        if self.offsets_centre != Some(rays.centre_u()) {
            for (x, offset) in (0..width).zip(&mut self.column_offsets) {
                *offset = rays.column_offset(x);
            }
            self.offsets_centre = Some(rays.centre_u());
        }
        self.fill(0..falling.start as usize, &sky);
        self.fill(falling.end as usize..width as usize, &sky);
        let mut x = falling.start;
        while x < falling.end {
            let direction = rays.direction(x);
            let to_ground = -origin.z / direction.z;
            let (ground_x, ground_y) = (origin.x + direction.x * to_ground, origin.y + direction.y * to_ground);
            let (surface, object) = ground.surface_at(ground_x, ground_y);
            let reach = ground.reach_along(ground_x, ground_y, ground_direction);
            let run = if reach > 0.0 { rays.ground_run(x, reach, falling.end) } else { 1 };
            let colour = shading.colour_facing_up(surface);
            let hit = FarHit { colour, class: surface.class().index(), object };
            self.fill(x as usize..(x + run) as usize, &hit);
            x += run;
        }
    }

    fn resize(&mut self, width: usize) {
        if self.distances.len() == width {
            return;
        }
        self.distances.resize(width, f64::INFINITY);
        self.colours.iter_mut().for_each(|channel| channel.resize(width, 0.0));
        self.classes.resize(width, 0);
        self.objects.resize(width, 0);
        self.column_offsets.resize(width, 0.0);
        self.offsets_centre = None;
        self.entries.resize(width, f64::INFINITY);
        self.faces.resize(width, 0);
    }

    /// Puts `hit` in every column of `columns`.
    #[inline(always)]
    fn fill(&mut self, columns: Range<usize>, hit: &FarHit) {
        for (channel, value) in self.colours.iter_mut().zip(hit.colour) {
            channel[columns.clone()].fill(value);
        }
        if !self.colours_only {
            self.classes[columns.clone()].fill(hit.class);
            self.objects[columns].fill(hit.object);
        }
    }

    /// Lets `shape` take the pixels of `columns` where it is nearer than what they show.
    pub fn add_shape(&mut self, shape: &Shape, columns: RangeInclusive<u32>, rays: &RowRays, shading: &SurfaceShading) {
        // One loop per kind of shape, so that each kind's intersection is inlined into its loop.
        match shape {
            Shape::Quad(quad) => {
                let span = span_of(columns);
                quad.entries(rays, self.column_run(span.clone()));
                self.take_entries(span, quad.surface(), quad.object(), |face| quad.face_normal(face), shading);
            }
            Shape::Cylinder(cylinder) => {
                self.add_hits(columns, shading, |x, nearest| cylinder.intersect(&rays.ray(x), nearest))
            }
            Shape::Sphere(sphere) => {
                self.add_hits(columns, shading, |x, nearest| sphere.intersect(&rays.ray(x), nearest))
            }
            Shape::Box(part) => {
                let (part, span) = (part.along_row(rays), span_of(columns));
                part.entries(self.column_run(span.clone()));
                self.take_entries(span, part.surface(), part.object(), |face| part.face_normal(face), shading);
            }
        }
    }

    /// The columns of `span` for a shape's test of many columns at once.
    fn column_run(&mut self, span: Range<usize>) -> ColumnRun<'_> {
        ColumnRun {
            column_offsets: &self.column_offsets[span.clone()],
            nearest: &self.distances[span.clone()],
            entries: &mut self.entries[..span.len()],
            faces: &mut self.faces[..span.len()],
        }
    }

    /// Lets a shape of `surface` and `object` take the pixels of `span` where its entries (worked
    /// out for the whole span first, in the scratch lists) are finite: each face's colour is
    /// shaded once, from `face_normal`.
    fn take_entries(
        &mut self,
        span: Range<usize>,
        surface: Surface,
        object: ObjectId,
        face_normal: impl Fn(u8) -> Vector3<Field>,
        shading: &SurfaceShading,
    ) {
        let (entries, faces) = (&self.entries[..span.len()], &self.faces[..span.len()]);
        let class = surface.class().index();
        let mut face_colours: [Option<[f32; 3]>; 6] = [None; 6];
        let [luma, u, v] = self.colours.each_mut().map(|channel| &mut channel[span.clone()]);
        let pixels = self.distances[span.clone()].iter_mut().zip(luma.iter_mut().zip(u.iter_mut()).zip(v.iter_mut()));
        for ((&entry, &face), (distance, ((luma, u), v))) in entries.iter().zip(faces.iter()).zip(pixels) {
            if entry == f64::INFINITY {
                continue;
            }
            let [new_luma, new_u, new_v] =
                *face_colours[usize::from(face)].get_or_insert_with(|| shading.colour(surface, &face_normal(face)));
            (*distance, *luma, *u, *v) = (entry, new_luma, new_u, new_v);
        }
        if self.colours_only {
            return;
        }
        let labels = self.classes[span.clone()].iter_mut().zip(&mut self.objects[span]);
        for (&entry, (pixel_class, pixel_object)) in entries.iter().zip(labels) {
            if entry != f64::INFINITY {
                (*pixel_class, *pixel_object) = (class, object);
            }
        }
    }

    /// Lets the hits `intersect(column, nearest so far)` gives take the pixels of `columns`.
    fn add_hits(
        &mut self,
        columns: RangeInclusive<u32>,
        shading: &SurfaceShading,
        intersect: impl Fn(u32, f64) -> Option<Hit>,
    ) {
        // Neighbouring hits are mostly on one face: its colour is worked out once.
        let mut last_shaded: Option<(Surface, Vector3<Field>, [f32; 3])> = None;
        for x in columns {
            let column = x as usize;
            if let Some(hit) = intersect(x, self.distances[column]) {
                let colour = match last_shaded {
                    Some((surface, normal, colour)) if surface == hit.surface && normal == hit.normal => colour,
                    _ => {
                        let colour = shading.colour(hit.surface, &hit.normal);
                        last_shaded = Some((hit.surface, hit.normal, colour));
                        colour
                    }
                };
                self.distances[column] = hit.distance;
                for (channel, value) in self.colours.iter_mut().zip(colour) {
                    channel[column] = value;
                }
                if !self.colours_only {
                    self.classes[column] = hit.surface.class().index();
                    self.objects[column] = hit.object;
                }
            }
        }
    }

    /// From now on, writes only the colours and the distances (`true`), or the classes and the
    /// objects too (`false`, as a new row does).
    pub fn set_colours_only(&mut self, colours_only: bool) {
        self.colours_only = colours_only;
    }

    /// The colours the row shows, before the lens and the sensor: Y, U and V, column by column.
    pub fn colours(&self) -> [&[f32]; 3] {
        [&self.colours[0], &self.colours[1], &self.colours[2]]
    }

    /// The colour class index of each column (not kept up to date while only colours are written).
    pub fn classes(&self) -> &[u8] {
        &self.classes
    }

    /// The object each column shows (not kept up to date while only colours are written).
    pub fn objects(&self) -> &[ObjectId] {
        &self.objects
    }
}

/// The columns of `columns` as a range of list indices.
fn span_of(columns: RangeInclusive<u32>) -> Range<usize> {
    *columns.start() as usize..*columns.end() as usize + 1
}
