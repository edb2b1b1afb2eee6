//! Command-line options for the pose a frame was taken with: head angles and body posture, which
//! give the camera model through the ERS-210 camera chain.

use std::path::Path;

use anyhow::{Context, Result, bail};
use clap::Args;
use cmpack_aibo::{
    BodyPosture, CameraModel, DEFAULT_STANCE_BODY_ANGLE, DEFAULT_STANCE_BODY_HEIGHT, HeadAngles, HeadGeometry,
};
use cmpack_vision::YuvImage;

use crate::values::{parse_angle, parse_head, parse_metres};

/// The head and body a frame was taken with (angles in radians, or degrees with a `deg` suffix).
#[derive(Debug, Args)]
pub struct CameraPoseArgs {
    /// Head angles TILT,PAN,ROLL when the frame was taken.
    #[arg(long, value_name = "TILT,PAN,ROLL", allow_hyphen_values = true, value_parser = parse_head)]
    head: [f64; 3],
    /// Body-centre height in metres; the default is the default stance's.
    #[arg(long, value_name = "H", allow_hyphen_values = true, value_parser = parse_metres, default_value_t = DEFAULT_STANCE_BODY_HEIGHT)]
    body_height: f64,
    /// Body pitch, positive nose down; the default is the default stance's.
    #[arg(long, value_name = "P", allow_hyphen_values = true, value_parser = parse_angle, default_value_t = DEFAULT_STANCE_BODY_ANGLE)]
    body_angle: f64,
}

/// The checked pose and the camera model it gives.
pub struct CameraPose {
    /// The body posture.
    pub posture: BodyPosture,
    /// The head angles, within their joint limits.
    pub head: HeadAngles,
    /// The camera in the robot frame.
    pub camera: CameraModel,
}

impl CameraPoseArgs {
    /// The pose, checked against the body's limits, with the camera model of the default head.
    pub fn camera_pose(&self) -> Result<CameraPose> {
        let head_geometry = HeadGeometry::default();
        let posture = BodyPosture::new(self.body_height, self.body_angle)?;
        let [tilt, pan, roll] = self.head;
        let head = HeadAngles::new(tilt, pan, roll, &head_geometry).context("--head")?;
        let camera = CameraModel::new(&head_geometry, &posture, &head);
        Ok(CameraPose { posture, head, camera })
    }
}

impl CameraPose {
    /// An error naming `path` when `image` is not the camera's size.
    pub fn check_frame_size(&self, image: &YuvImage, path: &Path) -> Result<()> {
        let (width, height) = (self.camera.intrinsics.width as usize, self.camera.intrinsics.height as usize);
        if (image.width(), image.height()) != (width, height) {
            bail!(
                "{}: the frame is {}x{}, the camera model's is {width}x{height}",
                path.display(),
                image.width(),
                image.height()
            );
        }
        Ok(())
    }
}
