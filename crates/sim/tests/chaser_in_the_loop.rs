//! The whole robot in the loop, alone with a ball that lies still: every camera frame rendered and
//! run through the real vision, PCBL and the world model from an unknown start, the chaser's
//! decision, the motion state machine walking the body (with slip) until the ball is in front of
//! it, and the kick asked for there.

use cmpack_agent::{Agent, AgentParameters, AgentSetup, CameraInput, Sensors, VisionPipeline};
use cmpack_aibo::HeadGeometry;
use cmpack_behavior::{Chaser, ChaserParameters, GameState, PlayerIdentity};
use cmpack_field::{Field, FieldColor};
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_geometry::{Isometry2, Point2, angle_difference};
use cmpack_localization::{MotionModel, ObservationModel, PcblParameters};
use cmpack_motion::MotionRequest;
use cmpack_sim::render::{RenderParameters, Renderer, Scene, Viewer, shipped_segmenter};
use cmpack_sim::{SimulatedRobot, WalkSlip};
use cmpack_vision::SegmenterOptions;
use cmpack_vision::objects::ObjectParameters;
use cmpack_vision::sonar::SonarParameters;
use cmpack_world::{RadialModel, RadialParameters, WorldParameters};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

fn agent(field: &Field) -> Agent {
    let setup = AgentSetup {
        field: field.clone(),
        head: HeadGeometry::default(),
        observation_model: ObservationModel::default(),
        motion_model: MotionModel::default(),
        pcbl: PcblParameters::default(),
        world: WorldParameters::default(),
        radial: RadialModel::new(RadialParameters::default()).unwrap(),
        parameters: AgentParameters::default(),
    };
    let segmenter = shipped_segmenter(SegmenterOptions::default()).unwrap();
    let vision =
        VisionPipeline::new(segmenter, ObjectParameters::default(), SonarParameters::default(), field).unwrap();
    let chaser = Chaser::new(ChaserParameters::default());
    Agent::new(PlayerIdentity::numbered(1, 2), FieldColor::Red, setup, vision, Box::new(chaser))
}

#[test]
fn a_chaser_alone_walks_up_behind_the_ball_and_kicks_it_towards_the_goal() {
    let field = Field::default();
    let ball = Point2::<FieldFrame>::new(0.3, 0.2);
    let mut robot =
        SimulatedRobot::new(Isometry2::<Robot, FieldFrame>::new(-0.7, -0.4, 0.8), WalkSlip::default()).unwrap();
    let mut agent = agent(&field);
    let mut renderer = Renderer::new(RenderParameters::default());
    let mut rng = Pcg64Mcg::seed_from_u64(5);
    let mut kicked_at = None;
    for tick in 1..=(30.0f64 / 0.008) as u64 {
        let time = tick as f64 * 0.008;
        let image = if tick % 5 == 0 {
            let viewer =
                Viewer { robot_to_field: robot.robot_to_field(), posture: robot.posture(), head: robot.head() };
            let scene = Scene::new(field.clone(), HeadGeometry::default(), viewer, Some(ball), Vec::new()).unwrap();
            Some(renderer.render(&scene, &mut rng).frame.to_yuv_image().unwrap())
        } else {
            None
        };
        let sensors = Sensors {
            time,
            camera: image.as_ref().map(CameraInput::Frame),
            posture: robot.posture(),
            head: robot.head(),
            body_odometry: robot.body_odometry(),
            motion_state: robot.motion_state(),
            messages: &[],
            game_state: GameState::Playing,
            penalised: false,
        };
        let actions = agent.step(&sensors);
        if matches!(actions.motion, MotionRequest::Play(_)) {
            kicked_at = Some((time, robot.robot_to_field()));
            break;
        }
        robot.apply(&actions);
        robot.step(time, &field, &mut rng).unwrap();
    }
    let (time, pose) = kicked_at.expect("the chaser never kicked");
    let ball_in_robot = pose.inverse_transform(ball);
    assert!(
        (0.0..0.3).contains(&ball_in_robot.x) && ball_in_robot.y.abs() < 0.1,
        "kicked at {time:.1} s with the ball at {ball_in_robot:?} in the robot frame"
    );
    let towards_goal = (Point2::<FieldFrame>::new(field.half_length(), 0.0) - ball).angle();
    assert!(angle_difference(pose.theta(), towards_goal).abs() < 0.6, "kicked facing {:.2} rad", pose.theta());
    let believed = agent.world().ball.belief().expect("the chaser saw the ball").position.mean;
    assert!(believed.distance(&ball) < 0.15, "it believed the ball at {believed:?}");
}
