//! The camera renderer: what an ERS-210 on the field sees, as a 176x144 YUV frame, with a label
//! image (colour class and object per pixel) and the truth about every visible object.

mod effects;
mod frame;
mod learned_threshold;
mod objects;
mod palette;
mod palette_threshold;
mod parameters;
mod pixel_rays;
mod renderer;
mod robot_model;
mod row_hits;
mod scene;
mod scene_shapes;
mod screen_bounds;
mod sensor_noise;
pub mod shapes;
mod shipped_table;
mod surface_shading;
mod truth;
mod vignetting;

pub use effects::CameraEffects;
pub use frame::{LabelImage, YuvFrame};
pub use learned_threshold::{LEARNING_SEED, LEARNING_VIEWS, learned_threshold_table};
pub use objects::{ObjectId, ObjectKind, SceneObject, SceneObjects, fixed_ids};
pub use palette::{Palette, Surface};
pub use palette_threshold::{
    RENDERED_MERGE_DENSITY, RENDERED_MIN_AREA, colour_class_file_text, rendered_colour_classes,
    rendered_threshold_table,
};
pub use parameters::RenderParameters;
pub use renderer::{RenderedView, Renderer};
pub use robot_model::RobotAppearance;
pub use scene::{RobotPlacement, Scene, SceneError, Team, Viewer};
pub use scene_shapes::SceneShapes;
pub use shipped_table::{shipped_color_classes, shipped_segmenter};
pub use truth::{CameraPoseTruth, CameraTruth, ObjectTruth, ViewTruth};
