//! The truth of a rendered view, as written to JSON: the camera (in the robot and field frames, with
//! its intrinsics and the posture and head angles behind it) and every visible object with its class,
//! pixel box, pixel count and true robot-frame position.

use cmpack_aibo::CameraIntrinsics;
use cmpack_field::FieldColor;
use cmpack_geometry::frames::{Field, Robot};
use cmpack_geometry::{Isometry2, Isometry3};
use serde::Serialize;

use crate::render::{ObjectId, ObjectKind, RenderedView, Scene};

/// A camera pose: lens position and the camera axes (columns: optical axis, left, up), both in the named frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CameraPoseTruth {
    /// Lens position, metres.
    pub position: [f64; 3],
    /// Rotation matrix, row by row, mapping camera-frame directions into the frame.
    pub rotation: [[f64; 3]; 3],
}

/// Everything about the viewer's camera.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CameraTruth {
    /// The viewer's robot frame in the field frame.
    pub viewer_pose_in_field: Isometry2<Robot, Field>,
    /// Body-centre height, metres.
    pub body_height: f64,
    /// Body pitch, radians, positive nose down.
    pub body_angle: f64,
    /// Head tilt, radians.
    pub head_tilt: f64,
    /// Head pan, radians.
    pub head_pan: f64,
    /// Head roll, radians.
    pub head_roll: f64,
    /// The camera in the robot frame.
    pub camera_in_robot: CameraPoseTruth,
    /// The camera in the field frame.
    pub camera_in_field: CameraPoseTruth,
    /// The intrinsics.
    pub intrinsics: CameraIntrinsics,
}

/// One visible object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectTruth {
    /// Its id, as in the object map.
    pub id: ObjectId,
    /// Its name.
    pub name: String,
    /// What it is.
    #[serde(flatten)]
    pub kind: ObjectKind,
    /// Its colour class.
    pub class: FieldColor,
    /// Inclusive pixel box `[x_min, y_min, x_max, y_max]` of its visible pixels.
    pub pixel_box: [u32; 4],
    /// Number of its visible pixels.
    pub pixel_count: u32,
    /// Its reference point (see [`crate::render::SceneObject::point_in_field`]) in the viewer's robot frame, metres.
    pub position_in_robot: Option<[f64; 3]>,
}

/// The truth of one view.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewTruth {
    /// The camera.
    pub camera: CameraTruth,
    /// Every object with at least one visible pixel, in id order.
    pub objects: Vec<ObjectTruth>,
}

fn pose_truth<From, To>(pose: &Isometry3<From, To>) -> CameraPoseTruth {
    let (position, matrix) = (pose.origin(), pose.rotation().matrix());
    CameraPoseTruth {
        position: [position.x, position.y, position.z],
        rotation: [0, 1, 2].map(|row| [matrix[(row, 0)], matrix[(row, 1)], matrix[(row, 2)]]),
    }
}

impl ViewTruth {
    /// The truth of `view`, rendered from `scene`.
    pub fn new(view: &RenderedView, scene: &Scene) -> Self {
        let viewer = scene.viewer();
        let camera = CameraTruth {
            viewer_pose_in_field: viewer.robot_to_field,
            body_height: viewer.posture.height(),
            body_angle: viewer.posture.angle(),
            head_tilt: viewer.head.tilt(),
            head_pan: viewer.head.pan(),
            head_roll: viewer.head.roll(),
            camera_in_robot: pose_truth(&view.camera.camera_to_robot),
            camera_in_field: pose_truth(&view.camera_to_field),
            intrinsics: view.camera.intrinsics,
        };
        let count = view.objects.len();
        let mut boxes = vec![[u32::MAX, u32::MAX, 0, 0]; count];
        let mut pixel_counts = vec![0u32; count];
        let labels = &view.labels;
        for y in 0..labels.height {
            for x in 0..labels.width {
                let id = usize::from(labels.object_at(x, y));
                let pixel_box = &mut boxes[id];
                *pixel_box = [pixel_box[0].min(x), pixel_box[1].min(y), pixel_box[2].max(x), pixel_box[3].max(y)];
                pixel_counts[id] += 1;
            }
        }
        let field_to_robot = viewer.robot_to_field.to_3d().inverse();
        let objects = view
            .objects
            .iter()
            .filter(|object| pixel_counts[usize::from(object.id)] > 0)
            .map(|object| ObjectTruth {
                id: object.id,
                name: object.name.clone(),
                kind: object.kind.clone(),
                class: object.class,
                pixel_box: boxes[usize::from(object.id)],
                pixel_count: pixel_counts[usize::from(object.id)],
                position_in_robot: object.point_in_field.map(|point_in_field| {
                    let point_in_robot = field_to_robot * point_in_field;
                    [point_in_robot.x, point_in_robot.y, point_in_robot.z]
                }),
            })
            .collect();
        ViewTruth { camera, objects }
    }

    /// The visible object named `name`, if it is visible.
    pub fn object(&self, name: &str) -> Option<&ObjectTruth> {
        self.objects.iter().find(|object| object.name == name)
    }
}
