//! The walk itself: how it goes ([`CorridorWalk`]) and what it leaves ([`WalkResult`]).

use std::path::Path;

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::{self, Robot};
use cmpack_vision::sonar::{SonarLine, SonarParameters, VisualSonar};
use cmpack_vision::{Segmentation, SegmenterOptions};
use cmpack_world::{RadialModel, RadialParameters};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

use crate::corridor_walk::CorridorWalkError;
use crate::render::{RenderParameters, Renderer, Scene, Viewer, shipped_segmenter};

/// How the walk goes (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorridorWalk {
    /// Distance between the two walls, metres (the carpet's width).
    pub corridor_width: f64,
    /// Leg of the triangles cutting the corridor's corners, metres.
    pub corner_cut: f64,
    /// Where the walk starts: the robot's pose in the field frame.
    pub robot_to_field_at_start: Isometry2<Robot, frames::Field>,
    /// Commanded forward speed, metres per second.
    pub forward_speed: f64,
    /// Commanded turn rate, radians per second.
    pub turn_rate: f64,
    /// Camera frames per second.
    pub frame_rate: f64,
    /// Head tilt while scanning, radians.
    pub head_tilt: f64,
    /// Largest head pan either side, radians.
    pub pan_amplitude: f64,
    /// Time for one scan from side to side and back, seconds.
    pub pan_period: f64,
    /// Seed of the camera noise.
    pub seed: u64,
}

impl Default for CorridorWalk {
    fn default() -> Self {
        Self {
            corridor_width: 1.2,
            corner_cut: 0.2,
            robot_to_field_at_start: Isometry2::new(-1.6, 0.0, 0.0),
            forward_speed: 0.15,
            turn_rate: 0.0,
            frame_rate: 25.0,
            head_tilt: -0.35,
            pan_amplitude: 1.0,
            pan_period: 3.0,
            seed: 0,
        }
    }
}

/// What the walk leaves behind.
#[derive(Debug, Clone)]
pub struct WalkResult {
    /// The radial model at the end.
    pub model: RadialModel,
    /// The sonar lines of the last frame (what the robot sees at the end).
    pub last_lines: Vec<SonarLine>,
    /// Frames processed.
    pub frames: usize,
    /// The robot's true pose at the end, in the field frame.
    pub robot_to_field: Isometry2<Robot, frames::Field>,
}

impl CorridorWalk {
    /// The corridor: the default field, narrowed to `corridor_width` between its side walls.
    pub fn field(&self) -> Result<Field, CorridorWalkError> {
        let text = format!("[carpet]\nwidth = {}\ncorner_cut = {}\n", self.corridor_width, self.corner_cut);
        Field::from_toml_str(&text, Path::new("<corridor>")).map_err(CorridorWalkError::Field)
    }

    /// Walks for `seconds` of simulation time, one frame each `1 / frame_rate` seconds.
    pub fn run(
        &self,
        seconds: f64,
        sonar_parameters: SonarParameters,
        radial: RadialParameters,
    ) -> Result<WalkResult, CorridorWalkError> {
        let field = self.field()?;
        let segmenter = shipped_segmenter(SegmenterOptions { merge_regions: false, ..Default::default() })
            .map_err(CorridorWalkError::Table)?;
        let mut sonar = VisualSonar::new(sonar_parameters, segmenter.classes())?;
        let mut model = RadialModel::new(radial)?;
        let mut renderer = Renderer::new(RenderParameters::default());
        let mut rng = Pcg64Mcg::seed_from_u64(self.seed);
        let mut segmentation = Segmentation::new();
        let geometry = HeadGeometry::default();
        let posture = BodyPosture::default();
        let frame_time = 1.0 / self.frame_rate;
        let motion_per_frame =
            Isometry2::<Robot, Robot>::new(self.forward_speed * frame_time, 0.0, self.turn_rate * frame_time);
        let frames = (seconds * self.frame_rate).floor() as usize + 1;
        let mut robot_to_field = self.robot_to_field_at_start;
        let mut last_lines = Vec::new();
        for frame in 0..frames {
            let now = frame as f64 * frame_time;
            if frame > 0 {
                robot_to_field = robot_to_field * motion_per_frame;
                model.motion_update(&motion_per_frame)?;
            }
            let pan = self.pan_amplitude * (std::f64::consts::TAU * now / self.pan_period).sin();
            let head = HeadAngles::new(self.head_tilt, pan, 0.0, &geometry).map_err(CorridorWalkError::Head)?;
            let viewer = Viewer { robot_to_field, posture, head };
            let scene = Scene::new(field.clone(), geometry.clone(), viewer, None, Vec::new())
                .map_err(|source| CorridorWalkError::Scene { frame, time: now, source })?;
            let view = renderer.render(&scene, &mut rng);
            let image = view.frame.to_yuv_image().map_err(CorridorWalkError::Image)?;
            segmenter.segment(&image, &mut segmentation);
            let lines = sonar.observe(&view.camera, &segmentation);
            model.vision_update(lines, now);
            if frame + 1 == frames {
                last_lines = lines.to_vec();
            }
        }
        Ok(WalkResult { model, last_lines, frames, robot_to_field })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_vision::sonar::SonarObjectKind;

    #[test]
    fn both_walls_come_out_continuous_and_where_they_are() {
        let walk = CorridorWalk::default();
        let result = walk.run(4.0, SonarParameters::default(), RadialParameters::default()).unwrap();
        let model = &result.model;
        let half_width = walk.corridor_width / 2.0;
        let robot_y = result.robot_to_field.y();
        for (side, wall_y) in [("left", half_width - robot_y), ("right", -half_width - robot_y)] {
            let bins: Vec<usize> = model
                .entries_of(SonarObjectKind::Wall)
                .filter(|(_, entry)| {
                    let point = entry.point_in_robot;
                    // The side walls within a metre ahead and behind, not the end wall far ahead.
                    point.y.signum() == wall_y.signum() && point.x.abs() < 1.0
                })
                .map(|(bin, entry)| {
                    let error = (entry.point_in_robot.y - wall_y).abs();
                    assert!(error < 0.1 * wall_y.abs(), "{side} wall bin {bin} at {:?}", entry.point_in_robot);
                    bin
                })
                .collect();
            assert!(bins.len() >= 12, "{side} wall: only bins {bins:?}");
            // Consecutive bins all the way (the left wall's bins rise from ahead, the right's wrap from 71 down).
            let mut sorted: Vec<i64> =
                bins.iter().map(|&bin| if bin > 36 { bin as i64 - 72 } else { bin as i64 }).collect();
            sorted.sort_unstable();
            assert!(sorted.windows(2).all(|pair| pair[1] == pair[0] + 1), "{side} wall has gaps: {sorted:?}");
        }
    }
}
