//! One evaluation run: a robot walks a random path with its head scanning, slipping as it goes and
//! carried off now and then, while each filter localizes from the same odometry and the same
//! landmark observations; every camera frame, each filter's error against the truth is recorded.

use std::time::Instant;

use cmpack_agent::{PerceptLandmarks, neck_ahead_of_body_centre, robot_odometry};
use cmpack_aibo::{BodyPosture, Ers210Body, HeadAngles};
use cmpack_field::Field;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, angle_difference};
use cmpack_localization::{LandmarkMap, Localizer, ObservationModel, PoseEstimate};
use cmpack_motion::{BuiltinGait, GaitSet, WalkEngine, WalkParameters, WalkSettings};
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

use crate::localization_eval::{
    ErrorTrack, FilterScores, FrameError, LocalizationEvalParameters, PLACE_TRIES, Perceiver, PerceptionKind,
    WaypointWalk, random_place,
};
use crate::{SimError, SlippingBody};

/// The camera runs every this many motion frames (25 Hz at 8 ms).
pub const MOTION_FRAMES_PER_CAMERA_FRAME: u64 = 5;

/// What one run is asked to do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSetup {
    /// How long the robot walks, seconds.
    pub seconds: f64,
    /// The run's seed: path, slip, kidnaps and camera noise.
    pub seed: u64,
    /// Rendered or modelled perception.
    pub perception: PerceptionKind,
}

/// One filter's estimate at one camera frame, for drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimateSample {
    /// Time, seconds.
    pub time: f64,
    /// The estimate.
    pub estimate: PoseEstimate,
}

/// One filter's record of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterRun {
    /// The filter's name.
    pub name: String,
    /// Its errors.
    pub track: ErrorTrack,
    /// Its estimate at every camera frame.
    pub estimates: Vec<EstimateSample>,
    /// Its scores.
    pub scores: FilterScores,
}

/// What a run leaves.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// The setup.
    pub setup: RunSetup,
    /// The true pose at every camera frame.
    pub truth: Vec<(f64, Isometry2<Robot, FieldFrame>)>,
    /// When the robot was carried off, seconds.
    pub kidnaps: Vec<f64>,
    /// Camera frames, and those with at least one landmark.
    pub frames: (usize, usize),
    /// Each filter's record, in the order given.
    pub filters: Vec<FilterRun>,
}

/// Cost of a filter's updates, accumulated.
#[derive(Debug, Clone, Copy, Default)]
struct Costs {
    sensor_seconds: f64,
    sensor_updates: u64,
    motion_seconds: f64,
    motion_updates: u64,
}

/// Runs the evaluation: `filters` (named) localize the walking robot; `model` is the observation
/// model of modelled perception.
pub fn run_localization_eval(
    setup: RunSetup,
    field: &Field,
    model: ObservationModel,
    parameters: &LocalizationEvalParameters,
    mut filters: Vec<(String, Box<dyn Localizer + Send>)>,
) -> Result<RunRecord, SimError> {
    let body = Ers210Body::default();
    let gaits = GaitSet {
        normal: WalkParameters::builtin(BuiltinGait::Trot),
        large_rotation: WalkParameters::builtin(BuiltinGait::LargeRotation),
    };
    let settings = WalkSettings::default();
    let motion_frame = settings.frame_period;
    let mut engine = WalkEngine::new(&body.legs, gaits, settings)?;
    let mut perceiver = Perceiver::new(setup.perception, field, model)?;
    let map = LandmarkMap::from_field(field);
    let percept_landmarks = PerceptLandmarks::new(field, &map);
    // The world (path, slip, kidnaps) and the perception (camera noise, modelled reports) draw from
    // streams of their own, so a run's walk is the same whichever perception it is seen through.
    let mut streams = Pcg64Mcg::seed_from_u64(setup.seed);
    let mut rng = Pcg64Mcg::seed_from_u64(streams.next_u64());
    let mut perception_rng = Pcg64Mcg::seed_from_u64(streams.next_u64());
    let start =
        random_place(field, parameters.field_margin, &mut rng).ok_or_else(|| no_room("the start", parameters))?;
    let mut truth: Isometry2<Robot, FieldFrame> =
        Isometry2::from_origin_and_heading(start, rng.random_range(-std::f64::consts::PI..std::f64::consts::PI));
    let mut walk = WaypointWalk::new(field, parameters, &mut rng);
    let mut slip = SlippingBody::new(parameters.slip);
    let mut tracks: Vec<ErrorTrack> =
        filters.iter().map(|_| ErrorTrack { segment_starts: vec![0.0], ..ErrorTrack::default() }).collect();
    let mut estimates: Vec<Vec<EstimateSample>> = filters.iter().map(|_| Vec::new()).collect();
    let mut costs = vec![Costs::default(); filters.len()];
    let mut record = RunRecord { setup, truth: Vec::new(), kidnaps: Vec::new(), frames: (0, 0), filters: Vec::new() };
    let mut pitch = engine.standing_posture().pitch;
    let mut next_kidnap = parameters.kidnap_interval;
    let motion_frames = (setup.seconds / motion_frame).round() as u64;
    for tick in 1..=motion_frames {
        let time = tick as f64 * motion_frame;
        if time >= next_kidnap && time < setup.seconds {
            truth = kidnapped(&truth, field, parameters, &mut rng)?;
            record.kidnaps.push(time);
            for track in &mut tracks {
                track.segment_starts.push(time);
            }
            next_kidnap += parameters.kidnap_interval;
        }
        engine.request(walk.command(&truth, field, parameters, &mut rng));
        let frame = engine.step();
        let new_pitch = frame.posture.pitch;
        let reported = robot_odometry(
            &frame.odometry,
            neck_ahead_of_body_centre(&body.head, pitch),
            neck_ahead_of_body_centre(&body.head, new_pitch),
        );
        pitch = new_pitch;
        let moved = truth * slip.achieved(time, &reported, &mut rng);
        if field.contains(moved.x(), moved.y()) {
            truth = moved;
        }
        for (index, (_, filter)) in filters.iter_mut().enumerate() {
            let started = Instant::now();
            filter.motion_update(&reported);
            costs[index].motion_seconds += started.elapsed().as_secs_f64();
            costs[index].motion_updates += 1;
        }
        if tick % MOTION_FRAMES_PER_CAMERA_FRAME != 0 {
            continue;
        }
        let (tilt, pan) = parameters.head_scan.at(time);
        let head = HeadAngles::new(tilt, pan, 0.0, &body.head)?;
        let posture = BodyPosture::new(frame.posture.height, frame.posture.pitch)?;
        let percepts = perceiver.perceive(field, &body.head, truth, posture, head, &mut perception_rng)?;
        let observations = percept_landmarks.observations(&percepts);
        record.frames.0 += 1;
        record.frames.1 += usize::from(!observations.is_empty());
        record.truth.push((time, truth));
        for (index, (_, filter)) in filters.iter_mut().enumerate() {
            if !observations.is_empty() {
                let started = Instant::now();
                filter.sensor_update(&observations);
                costs[index].sensor_seconds += started.elapsed().as_secs_f64();
                costs[index].sensor_updates += 1;
            }
            let estimate = filter.estimate();
            let believed = estimate.robot_to_field();
            tracks[index].frames.push(FrameError {
                time,
                position: believed.origin().distance(&truth.origin()),
                heading: angle_difference(believed.theta(), truth.theta()).abs(),
            });
            estimates[index].push(EstimateSample { time, estimate });
        }
    }
    for (((name, _), track), (estimates, costs)) in
        filters.into_iter().zip(tracks).zip(estimates.into_iter().zip(costs))
    {
        let per_update = |seconds: f64, count: u64| if count == 0 { 0.0 } else { seconds * 1e6 / count as f64 };
        let scores = track.scores(
            parameters,
            per_update(costs.sensor_seconds, costs.sensor_updates),
            per_update(costs.motion_seconds, costs.motion_updates),
        );
        record.filters.push(FilterRun { name, track, estimates, scores });
    }
    Ok(record)
}

/// The error of a margin that leaves no room on the carpet.
fn no_room(what: &'static str, parameters: &LocalizationEvalParameters) -> SimError {
    SimError::NoPlace {
        what,
        why: format!("field_margin = {} m leaves no room on the carpet", parameters.field_margin),
    }
}

/// A new true pose at least the kidnap distance away, facing anywhere.
fn kidnapped<R: Rng + ?Sized>(
    from: &Isometry2<Robot, FieldFrame>,
    field: &Field,
    parameters: &LocalizationEvalParameters,
    rng: &mut R,
) -> Result<Isometry2<Robot, FieldFrame>, SimError> {
    for _ in 0..PLACE_TRIES {
        let place = random_place(field, parameters.field_margin, rng).ok_or_else(|| no_room("a kidnap", parameters))?;
        if place.distance(&from.origin()) >= parameters.kidnap_min_distance {
            let heading = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            return Ok(Isometry2::from_origin_and_heading(place, heading));
        }
    }
    Err(SimError::NoPlace {
        what: "a kidnap",
        why: format!(
            "no place on the carpet found kidnap_min_distance = {} m from ({:.2}, {:.2})",
            parameters.kidnap_min_distance,
            from.x(),
            from.y()
        ),
    })
}
