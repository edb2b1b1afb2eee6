//! The AIBO cameras whose frames cmpack reads: the ERS-210's and the ERS-7's image size and
//! field of view.

use crate::HeadGeometry;

/// The ERS-7 camera's image, pixels: its full layer, 208x160 (Tekkotsu, `Shared/ERS7Info.h`,
/// `CameraResolutionX`/`CameraResolutionY`, github.com/touretzkyds/Tekkotsu).
const ERS7_IMAGE_SIZE: (u32, u32) = (208, 160);

/// The ERS-7 camera's horizontal field of view, degrees (Tekkotsu, `Shared/ERS7Info.h`, `CameraHorizFOV`).
const ERS7_HORIZONTAL_FOV_DEGREES: f64 = 56.9;

/// The ERS-7 camera's vertical field of view, degrees (Tekkotsu, `Shared/ERS7Info.h`, `CameraVertFOV`).
const ERS7_VERTICAL_FOV_DEGREES: f64 = 45.2;

/// Which robot's camera took a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AiboCamera {
    /// The ERS-210's: 176x144, 57.6 x 47.8 degrees (the built-in [`HeadGeometry`]'s).
    Ers210,
    /// The ERS-7's: 208x160, 56.9 x 45.2 degrees.
    Ers7,
}

impl AiboCamera {
    /// Every camera, in the order they are offered.
    pub const ALL: [Self; 2] = [Self::Ers210, Self::Ers7];

    /// The robot's name, as people write it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ers210 => "ERS-210",
            Self::Ers7 => "ERS-7",
        }
    }

    /// The camera's image, width by height, pixels.
    pub fn image_size(self) -> (u32, u32) {
        match self {
            Self::Ers210 => {
                let head = HeadGeometry::default();
                (head.image_width, head.image_height)
            }
            Self::Ers7 => ERS7_IMAGE_SIZE,
        }
    }

    /// The camera whose image is `width` x `height`, if one is.
    pub fn of_image_size(width: u32, height: u32) -> Option<Self> {
        Self::ALL.into_iter().find(|camera| camera.image_size() == (width, height))
    }

    /// `head` with this camera's image size and field of view. The rest of the head (its links,
    /// joint limits and frame rate) is kept: cmpack models the ERS-210's head chain only, so an
    /// ERS-7 frame is located through the ERS-210's neck and lens offsets.
    pub fn fitted_to(self, head: &HeadGeometry) -> HeadGeometry {
        let (image_width, image_height) = self.image_size();
        let (horizontal_fov, vertical_fov) = match self {
            Self::Ers210 => {
                let built_in = HeadGeometry::default();
                (built_in.horizontal_fov, built_in.vertical_fov)
            }
            Self::Ers7 => (ERS7_HORIZONTAL_FOV_DEGREES.to_radians(), ERS7_VERTICAL_FOV_DEGREES.to_radians()),
        };
        HeadGeometry { image_width, image_height, horizontal_fov, vertical_fov, ..head.clone() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_camera_is_known_by_its_frame_size_and_keeps_the_head_chain() {
        assert_eq!(AiboCamera::of_image_size(176, 144), Some(AiboCamera::Ers210));
        assert_eq!(AiboCamera::of_image_size(208, 160), Some(AiboCamera::Ers7));
        assert_eq!(AiboCamera::of_image_size(416, 320), None);
        let head = HeadGeometry::default();
        assert_eq!(AiboCamera::Ers210.fitted_to(&head), head);
        let ers7 = AiboCamera::Ers7.fitted_to(&head);
        assert_eq!((ers7.image_width, ers7.image_height), (208, 160));
        assert!((ers7.horizontal_fov.to_degrees() - 56.9).abs() < 1e-9);
        assert!((ers7.vertical_fov.to_degrees() - 45.2).abs() < 1e-9);
        assert_eq!((ers7.neck_to_camera, ers7.tilt), (head.neck_to_camera, head.tilt));
    }
}
