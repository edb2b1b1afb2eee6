//! What one traced scan line shows (the CMPack'02 report's list): where the line is visible, its first
//! stretch of clear field, and the nearest wall, field line (stripe), robot, red robot, blue robot,
//! ball and goals along it, each at the ground distance where it meets the floor.

use cmpack_geometry::Point2;
use cmpack_geometry::frames::Image;
use serde::Serialize;

use crate::sonar::{LineRun, SonarColors, SonarParameters};

/// The kinds of thing the sonar finds along a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SonarObjectKind {
    /// The field wall (white, with no carpet behind it).
    Wall,
    /// A field line (a narrow white stretch with carpet behind it).
    Stripe,
    /// An obstacle of no other kind: anything that is not carpet.
    Robot,
    /// A red uniform.
    RedRobot,
    /// A blue uniform.
    BlueRobot,
    /// The ball.
    Ball,
    /// The sky-blue goal.
    CyanGoal,
    /// The yellow goal.
    YellowGoal,
}

impl SonarObjectKind {
    /// Every kind, in declaration order (the order of [`index`](Self::index)).
    pub const ALL: [SonarObjectKind; 8] = [
        SonarObjectKind::Wall,
        SonarObjectKind::Stripe,
        SonarObjectKind::Robot,
        SonarObjectKind::RedRobot,
        SonarObjectKind::BlueRobot,
        SonarObjectKind::Ball,
        SonarObjectKind::CyanGoal,
        SonarObjectKind::YellowGoal,
    ];

    /// Position in [`ALL`](Self::ALL).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The name used in files and pictures.
    pub fn name(self) -> &'static str {
        match self {
            SonarObjectKind::Wall => "wall",
            SonarObjectKind::Stripe => "stripe",
            SonarObjectKind::Robot => "robot",
            SonarObjectKind::RedRobot => "red_robot",
            SonarObjectKind::BlueRobot => "blue_robot",
            SonarObjectKind::Ball => "ball",
            SonarObjectKind::CyanGoal => "cyan_goal",
            SonarObjectKind::YellowGoal => "yellow_goal",
        }
    }

    /// Whether it hides what is behind it from the camera (everything but a field line).
    pub fn occludes(self) -> bool {
        self != SonarObjectKind::Stripe
    }
}

/// One thing found on a line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SonarObject {
    /// What it is.
    pub kind: SonarObjectKind,
    /// Ground distance from the base of the neck along the line, metres.
    pub distance: f64,
    /// Where on the line, in the image, it meets the floor (continuous image coordinates).
    pub image_point: [f64; 2],
}

/// What one line shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LineObjects {
    /// Ground distance of the nearest point of the line that is seen, metres.
    pub visible_start: f64,
    /// Ground distance of the farthest point of the line that is seen well enough to tell what is
    /// there (a last run shorter than the noise limit is not), metres.
    pub visible_end: f64,
    /// Start of the first stretch of clear field (carpet and field lines), if the line has one.
    pub clear_start: Option<f64>,
    /// End of that stretch.
    pub clear_end: Option<f64>,
    /// The nearest thing of each kind found, nearest first.
    pub objects: Vec<SonarObject>,
}

impl LineObjects {
    /// The nearest thing of `kind`, if one was found.
    pub fn find(&self, kind: SonarObjectKind) -> Option<&SonarObject> {
        self.objects.iter().find(|object| object.kind == kind)
    }

    /// Ground distance beyond which this line saw nothing: the nearest occluding object, or the visible end.
    pub fn seen_until(&self) -> f64 {
        self.objects
            .iter()
            .filter(|object| object.kind.occludes())
            .map(|object| object.distance)
            .fold(self.visible_end, f64::min)
    }
}

/// A run after noise removal: one colour over consecutive runs of the line.
#[derive(Debug, Clone, Copy)]
struct Stretch {
    class: u8,
    start: Point2<Image>,
    near_range: f64,
    far_range: f64,
}

/// Joins runs of fewer than `min_run_samples` samples to the stretch before them (leading ones to
/// the stretch after them), and neighbours of one class into one stretch. A short white run between
/// green ones (more than noise behind it) is kept: a field line far away is only a pixel or two wide.
fn stretches(runs: &[LineRun], colors: &SonarColors, min_run_samples: u32, out: &mut Vec<Stretch>) {
    out.clear();
    let mut leading_noise: Option<(Point2<Image>, f64)> = None;
    for (index, run) in runs.iter().enumerate() {
        let is_green = |neighbour: Option<&LineRun>| neighbour.is_some_and(|neighbour| neighbour.class == colors.green);
        // The carpet behind must be more than noise itself (else a speckle at a wall's foot would move it).
        let carpet_behind = is_green(runs.get(index + 1)) && runs[index + 1].samples >= min_run_samples;
        let between_green = index > 0 && is_green(runs.get(index - 1)) && carpet_behind;
        let noise = run.samples < min_run_samples && !(run.class == colors.white && between_green);
        match out.last_mut() {
            Some(last) if noise || last.class == run.class => last.far_range = run.far_range,
            None if noise => {
                leading_noise.get_or_insert((run.start, run.near_range));
            }
            _ => {
                let (start, near_range) = leading_noise.take().unwrap_or((run.start, run.near_range));
                out.push(Stretch { class: run.class, start, near_range, far_range: run.far_range });
            }
        }
    }
    if let (Some(last), true) = (runs.last(), out.is_empty()) {
        let (start, near_range) = leading_noise.unwrap_or((last.start, last.near_range));
        out.push(Stretch { class: last.class, start, near_range, far_range: last.far_range });
    }
}

/// Working memory of [`line_objects`], kept between lines and frames.
#[derive(Debug, Clone, Default)]
pub struct StretchBuffer {
    stretches: Vec<Stretch>,
}

/// Finds the objects along a traced line from its runs (near to far); `buffer` is working memory.
/// Each obstacle is placed where its block of non-carpet stretches meets the carpet, or, when the
/// line comes into the image on it, where the line comes in (the nearest the line can see of it).
pub fn line_objects(
    runs: &[LineRun],
    colors: &SonarColors,
    parameters: &SonarParameters,
    buffer: &mut StretchBuffer,
) -> Option<LineObjects> {
    let (first, last) = (runs.first()?, runs.last()?);
    stretches(runs, colors, parameters.min_run_samples, &mut buffer.stretches);
    let mut found = LineObjects {
        visible_start: first.near_range,
        // A last run too short to tell what it is shows nothing: the line is seen up to where it begins.
        visible_end: if last.samples < parameters.min_run_samples && runs.len() > 1 {
            last.near_range
        } else {
            last.far_range
        },
        clear_start: None,
        clear_end: None,
        objects: Vec::new(),
    };
    let all = &buffer.stretches;
    // Where the current block of obstacles meets the floor: its parts (a robot's uniform above its
    // legs, say) are as far away as that.
    let mut block_start: Option<&Stretch> = None;
    let mut clear_open = true;
    for (index, stretch) in all.iter().enumerate() {
        let not_behind_obstacle = block_start.is_none();
        let foot_seen = index > 0 && not_behind_obstacle;
        let is_floor = if stretch.class == colors.green {
            true
        } else if stretch.class == colors.white {
            let green_behind = all.get(index + 1).is_some_and(|next| next.class == colors.green);
            let width = stretch.far_range - stretch.near_range;
            not_behind_obstacle && green_behind && width <= parameters.stripe_max_width
        } else {
            false
        };
        if is_floor {
            if stretch.class == colors.white {
                record(&mut found, SonarObjectKind::Stripe, stretch);
            } else if clear_open && found.clear_start.is_none() {
                found.clear_start = Some(stretch.near_range);
            }
            if clear_open && found.clear_start.is_some() {
                found.clear_end = Some(stretch.far_range);
            }
            block_start = None;
            continue;
        }
        clear_open = false;
        let base = *block_start.get_or_insert(stretch);
        let kind = kind_of(stretch.class, colors);
        match kind {
            // A wall or goal whose foot is not seen (behind an obstacle, or before the line comes into
            // the image) is at no distance the line can tell.
            SonarObjectKind::Wall | SonarObjectKind::CyanGoal | SonarObjectKind::YellowGoal => {
                if foot_seen {
                    record(&mut found, kind, stretch);
                }
                break;
            }
            _ => record(&mut found, kind, base),
        }
    }
    found.objects.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    Some(found)
}

fn kind_of(class: u8, colors: &SonarColors) -> SonarObjectKind {
    match class {
        class if class == colors.white => SonarObjectKind::Wall,
        class if class == colors.orange => SonarObjectKind::Ball,
        class if class == colors.cyan => SonarObjectKind::CyanGoal,
        class if class == colors.yellow => SonarObjectKind::YellowGoal,
        class if class == colors.red => SonarObjectKind::RedRobot,
        class if class == colors.blue => SonarObjectKind::BlueRobot,
        _ => SonarObjectKind::Robot,
    }
}

/// Records `kind` at where `base` meets the floor, unless a nearer one is already recorded.
fn record(found: &mut LineObjects, kind: SonarObjectKind, base: &Stretch) {
    if found.find(kind).is_none() {
        found.objects.push(SonarObject { kind, distance: base.near_range, image_point: [base.start.x, base.start.y] });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const COLORS: SonarColors = SonarColors { green: 5, white: 6, orange: 1, cyan: 4, yellow: 3, red: 7, blue: 8 };

    /// Runs from `(class, samples, ground length)` laid end to end from 0.2 m, one image pixel per sample.
    fn runs(parts: &[(u8, u32, f64)]) -> Vec<LineRun> {
        let (mut range, mut pixel) = (0.2, 0.0);
        parts
            .iter()
            .map(|&(class, samples, length)| {
                let run = LineRun {
                    class,
                    start: Point2::new(88.0, 144.0 - pixel),
                    end: Point2::new(88.0, 144.0 - pixel - f64::from(samples)),
                    samples,
                    near_range: range,
                    far_range: range + length,
                };
                range += length;
                pixel += f64::from(samples);
                run
            })
            .collect()
    }

    fn objects_of(parts: &[(u8, u32, f64)]) -> LineObjects {
        line_objects(&runs(parts), &COLORS, &SonarParameters::default(), &mut StretchBuffer::default()).unwrap()
    }

    fn distance(found: &LineObjects, kind: SonarObjectKind) -> Option<f64> {
        found.find(kind).map(|object| object.distance)
    }

    #[test]
    fn a_narrow_white_stretch_with_carpet_behind_is_a_stripe_and_a_wide_one_a_wall() {
        let found = objects_of(&[(5, 20, 0.5), (6, 3, 0.05), (5, 10, 0.4), (6, 12, 0.9), (0, 9, 2.0)]);
        assert_eq!(distance(&found, SonarObjectKind::Stripe), Some(0.7));
        assert!((distance(&found, SonarObjectKind::Wall).unwrap() - 1.15).abs() < 1e-12);
        assert_eq!((found.visible_start, found.clear_start), (0.2, Some(0.2)));
        assert!((found.clear_end.unwrap() - 1.15).abs() < 1e-12);
        assert!((found.visible_end - 4.05).abs() < 1e-12);
        // The floor beyond the wall is not a robot.
        assert_eq!(distance(&found, SonarObjectKind::Robot), None);
        assert!((found.seen_until() - 1.15).abs() < 1e-12);
    }

    #[test]
    fn a_one_pixel_white_run_between_carpet_is_a_far_field_line_but_other_single_pixels_are_noise() {
        let found = objects_of(&[(5, 20, 0.8), (6, 1, 0.06), (5, 10, 0.5), (0, 1, 0.05), (5, 10, 0.5)]);
        assert_eq!(distance(&found, SonarObjectKind::Stripe), Some(1.0));
        assert_eq!(distance(&found, SonarObjectKind::Robot), None);
        assert!((found.clear_end.unwrap() - 2.11).abs() < 1e-12);
        // A white speckle just before the wall, with only a speckle of carpet behind it, is noise.
        let found = objects_of(&[(5, 20, 0.8), (6, 1, 0.06), (5, 1, 0.06), (6, 10, 0.9), (0, 5, 1.0)]);
        assert_eq!(distance(&found, SonarObjectKind::Stripe), None);
        assert!((distance(&found, SonarObjectKind::Wall).unwrap() - 1.12).abs() < 1e-12);
    }

    #[test]
    fn a_robots_uniform_is_as_far_as_its_legs_and_what_stands_behind_it_is_not_placed() {
        let found = objects_of(&[(5, 20, 0.6), (0, 6, 0.1), (7, 5, 0.3), (0, 4, 0.2), (6, 8, 0.5), (4, 8, 1.0)]);
        assert_eq!(distance(&found, SonarObjectKind::Robot), Some(0.8));
        assert_eq!(distance(&found, SonarObjectKind::RedRobot), Some(0.8));
        assert_eq!(distance(&found, SonarObjectKind::Wall), None);
        assert_eq!(distance(&found, SonarObjectKind::CyanGoal), None);
        assert_eq!(found.clear_end, Some(0.8));
    }

    #[test]
    fn noise_runs_are_absorbed_and_ball_and_goal_are_found_where_they_meet_the_carpet() {
        let found = objects_of(&[
            (0, 1, 0.01),
            (5, 10, 0.3),
            (7, 1, 0.01),
            (5, 10, 0.3),
            (1, 6, 0.08),
            (5, 8, 0.5),
            (3, 20, 0.6),
        ]);
        assert_eq!(found.clear_start, Some(0.2));
        assert_eq!(distance(&found, SonarObjectKind::RedRobot), None);
        assert_eq!(distance(&found, SonarObjectKind::Robot), None);
        assert!((distance(&found, SonarObjectKind::Ball).unwrap() - 0.82).abs() < 1e-12);
        assert!((distance(&found, SonarObjectKind::YellowGoal).unwrap() - 1.40).abs() < 1e-12);
        assert!((found.clear_end.unwrap() - 0.82).abs() < 1e-12);
        let kinds: Vec<SonarObjectKind> = found.objects.iter().map(|object| object.kind).collect();
        assert_eq!(kinds, [SonarObjectKind::Ball, SonarObjectKind::YellowGoal]);
    }

    #[test]
    fn a_line_that_starts_on_an_obstacle_has_no_clear_field_and_an_empty_line_nothing() {
        let found = objects_of(&[(8, 10, 0.2), (5, 10, 0.5)]);
        assert_eq!((found.clear_start, found.clear_end), (None, None));
        assert_eq!(distance(&found, SonarObjectKind::BlueRobot), Some(0.2));
        // A line that leaves the image on a sliver of white is seen up to the sliver, which is no wall.
        let found = objects_of(&[(5, 10, 0.5), (6, 1, 0.01)]);
        assert_eq!((found.visible_end, distance(&found, SonarObjectKind::Wall)), (0.7, None));
        // A line that comes into the image on the wall does not see where the wall stands.
        let found = objects_of(&[(6, 10, 0.6), (0, 10, 2.0)]);
        assert_eq!(distance(&found, SonarObjectKind::Wall), None);
        assert!(line_objects(&[], &COLORS, &SonarParameters::default(), &mut StretchBuffer::default()).is_none());
    }
}
