//! The high-level vision of the CMPack'02 report (section 1.2): the ball, the markers, the goals and
//! the robots, each found from the regions of a segmentation and located in the robot frame
//! through the camera chain.

mod ball;
mod ball_filters;
mod confidence;
mod detector;
mod goal;
mod goal_corners;
mod goal_filters;
mod marker;
mod marker_filters;
mod parameters;
mod ring_histogram;
mod robot;
mod robot_merge;
#[cfg(test)]
mod test_maps;
mod view_geometry;
mod visual_object;

pub use ball::{BallCircle, BallDetector, ball_by_size, ball_on_plane, touches_image_edge};
pub use ball_filters::{
    circle_fill_confidence, divergence_confidence, fringe_confidence, passes_size_filter, squareness_confidence,
    surround_confidence,
};
pub use confidence::{agreement_confidence, falling_ramp, gaussian_falloff};
pub use detector::{ObjectDetector, Percepts};
pub use goal::{GOAL_COLOURS, GoalDetector, GoalPercept};
pub use goal_corners::{
    BOTTOM_LEFT, BOTTOM_RIGHT, CornerSearchLimits, GoalCorners, TOP_LEFT, TOP_RIGHT, ascend_to_corner,
    find_goal_corners, image_right_of, scan_to_end, search_corner,
};
pub use goal_filters::{
    clear_of_border, green_below_confidence, near_border, outside_confidence, probe_fraction, probes_along,
    ratio_confidence, verticality_confidence,
};
pub use marker::{MARKER_PARTNER_COLOURS, MarkerDetector, MarkerPercept};
pub use marker_filters::{ray_spread_confidence, separation_confidence, similar_size_confidence};
pub use parameters::{BallParameters, GoalParameters, MarkerParameters, ObjectParameters, RobotParameters};
pub use ring_histogram::ColorHistogram;
pub use robot::{RobotDetector, RobotPercept, UNIFORM_COLOURS};
pub use robot_merge::{RowExtents, belong_together, group_patches};
pub use view_geometry::{bearing_of_pixel, color_at, elevation_of_pixel, locate_vertical_segment};
pub use visual_object::VisualObject;
