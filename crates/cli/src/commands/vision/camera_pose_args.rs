//! Command-line options for the pose a frame was taken with: head angles, body posture and which
//! robot's camera, which give the camera model through the ERS-210 camera chain.

use std::path::Path;

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use cmpack_aibo::{
    AiboCamera, BodyPosture, CameraModel, DEFAULT_STANCE_BODY_ANGLE, DEFAULT_STANCE_BODY_HEIGHT, HeadAngles,
    HeadGeometry,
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
    /// Which robot's camera took the frame [default: the one whose image is the frame's size].
    #[arg(long, value_enum, value_name = "ers210|ers7")]
    camera: Option<CameraArg>,
}

/// The cameras on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CameraArg {
    /// The ERS-210's: 176x144, 57.6 x 47.8 degrees.
    Ers210,
    /// The ERS-7's: 208x160, 56.9 x 45.2 degrees.
    Ers7,
}

impl From<CameraArg> for AiboCamera {
    fn from(camera: CameraArg) -> Self {
        match camera {
            CameraArg::Ers210 => AiboCamera::Ers210,
            CameraArg::Ers7 => AiboCamera::Ers7,
        }
    }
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
    /// The pose `image` (read from `path`) was taken with, checked against the body's limits, with
    /// the model of the camera asked for, or else of the camera whose image is the frame's size;
    /// a frame of another size is an error naming `path`.
    pub fn camera_pose(&self, image: &YuvImage, path: &Path) -> Result<CameraPose> {
        let posture = BodyPosture::new(self.body_height, self.body_angle)?;
        let [tilt, pan, roll] = self.head;
        let head = HeadAngles::new(tilt, pan, roll, &HeadGeometry::default()).context("--head")?;
        // Frames are at most MAX_IMAGE_SIDE pixels a side, well within u32.
        let (width, height) = (image.width() as u32, image.height() as u32);
        let camera = match self.camera.map(AiboCamera::from) {
            Some(camera) if camera.image_size() == (width, height) => camera,
            Some(camera) => {
                let (camera_width, camera_height) = camera.image_size();
                bail!(
                    "{}: the frame is {width}x{height}, the {} camera's is {camera_width}x{camera_height}",
                    path.display(),
                    camera.name()
                )
            }
            None => AiboCamera::of_image_size(width, height).with_context(|| {
                let known: Vec<String> = AiboCamera::ALL
                    .iter()
                    .map(|camera| {
                        format!("the {}'s {}x{}", camera.name(), camera.image_size().0, camera.image_size().1)
                    })
                    .collect();
                format!(
                    "{}: the frame is {width}x{height}, which is no camera's known here ({}); give --camera",
                    path.display(),
                    known.join(", ")
                )
            })?,
        };
        let camera = CameraModel::new(&camera.fitted_to(&HeadGeometry::default()), &posture, &head);
        Ok(CameraPose { posture, head, camera })
    }
}
