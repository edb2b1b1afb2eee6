//! `cmpack render`: draws what a robot's camera sees from a given pose and head state, with its truth.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use cmpack_aibo::{BodyPosture, DEFAULT_STANCE_BODY_ANGLE, DEFAULT_STANCE_BODY_HEIGHT, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::frames::{self, Robot};
use cmpack_geometry::{Isometry2, Point2};
use cmpack_sim::render::{
    CameraEffects, RenderParameters, RenderedView, Renderer, RobotPlacement, Scene, Team, ViewTruth, Viewer,
};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

use crate::output::{check_output_paths, check_png_paths, write_atomically};
use crate::picture::{png_from_gray, png_from_rgb};
use crate::values::{parse_angle, parse_field_point, parse_head, parse_metres, parse_tuple, seed};

/// Render a robot's camera view of the field (positions in metres in the field frame; angles in
/// radians, or degrees with a `deg` suffix).
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The viewing robot's pose X,Y,THETA.
    #[arg(long = "pose", value_name = "X,Y,THETA", allow_hyphen_values = true, value_parser = parse_pose)]
    robot_to_field: Isometry2<Robot, frames::Field>,
    /// Head angles TILT,PAN,ROLL (default: level, tilt equal to the body angle so the camera looks horizontally).
    #[arg(long, value_name = "TILT,PAN,ROLL", allow_hyphen_values = true, value_parser = parse_head)]
    head: Option<[f64; 3]>,
    /// Body-centre height in metres; the default is the default stance's.
    #[arg(long, value_name = "H", allow_hyphen_values = true, value_parser = parse_metres, default_value_t = DEFAULT_STANCE_BODY_HEIGHT)]
    body_height: f64,
    /// Body pitch, positive nose down; the default is the default stance's.
    #[arg(long, value_name = "P", allow_hyphen_values = true, value_parser = parse_angle, default_value_t = DEFAULT_STANCE_BODY_ANGLE)]
    body_angle: f64,
    /// The ball's position X,Y (default: no ball).
    #[arg(long = "ball", value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_field_point)]
    ball_in_field: Option<Point2<frames::Field>>,
    /// Another robot, TEAM:X,Y,THETA with TEAM red or blue; repeat for more.
    #[arg(long = "robot", value_name = "red|blue:X,Y,THETA", allow_hyphen_values = true, value_parser = parse_robot)]
    robots: Vec<RobotPlacement>,
    /// A field file (TOML) instead of the built-in field.
    #[arg(long, value_name = "FIELD.toml")]
    field: Option<PathBuf>,
    /// A renderer parameter file (TOML: palette, camera effects, robot sizes) instead of the built-in one.
    #[arg(long, value_name = "RENDER.toml")]
    render_parameters: Option<PathBuf>,
    /// Seed of the sensor noise.
    #[arg(long, default_value_t = 0, allow_hyphen_values = true, value_parser = seed)]
    seed: u64,
    /// No noise, vignetting or shading: every pixel in its palette colour.
    #[arg(long)]
    clean: bool,
    /// The frame as an RGB PNG.
    #[arg(short = 'o', long = "output", value_name = "VIEW.png")]
    output: PathBuf,
    /// The frame as planar Y, U, V bytes.
    #[arg(long, value_name = "VIEW.yuv")]
    yuv: Option<PathBuf>,
    /// The colour-class index of every pixel as an 8-bit grey PNG.
    #[arg(long, value_name = "LABELS.png")]
    labels: Option<PathBuf>,
    /// The camera and every visible object as JSON.
    #[arg(long, value_name = "TRUTH.json")]
    truth: Option<PathBuf>,
}

fn parse_pose(text: &str) -> Result<Isometry2<Robot, frames::Field>, String> {
    let [x, y, theta] = parse_tuple(text, "X,Y,THETA", [parse_metres, parse_metres, parse_angle])?;
    Ok(Isometry2::new(x, y, theta))
}

fn parse_robot(text: &str) -> Result<RobotPlacement, String> {
    let (team, pose) = text.split_once(':').ok_or_else(|| format!("`{text}`: expected TEAM:X,Y,THETA"))?;
    let team = match team.trim() {
        "red" => Team::Red,
        "blue" => Team::Blue,
        other => return Err(format!("`{other}` is not a team (red or blue)")),
    };
    Ok(RobotPlacement { team, robot_to_field: parse_pose(pose)? })
}

impl RenderArgs {
    /// Renders the view and writes every asked-for file.
    pub fn run(self) -> Result<()> {
        check_png_paths(&[(Some(self.output.as_path()), "--output"), (self.labels.as_deref(), "--labels")])?;
        check_output_paths(&[
            (Some(self.output.as_path()), "--output"),
            (self.yuv.as_deref(), "--yuv"),
            (self.labels.as_deref(), "--labels"),
            (self.truth.as_deref(), "--truth"),
        ])?;
        let field = match &self.field {
            Some(path) => Field::from_toml_file(path)?,
            None => Field::default(),
        };
        let mut parameters = match &self.render_parameters {
            Some(path) => RenderParameters::from_toml_file(path)?,
            None => RenderParameters::default(),
        };
        if self.clean {
            parameters.effects = CameraEffects::clean();
        }
        let request = ViewRequest {
            robot_to_field: self.robot_to_field,
            head: self.head,
            body_height: self.body_height,
            body_angle: self.body_angle,
            ball_in_field: self.ball_in_field,
            robots: self.robots.clone(),
            seed: self.seed,
        };
        let (view, scene) = request.render(field, parameters)?;
        self.write_outputs(&view, &scene)
    }

    fn write_outputs(&self, view: &RenderedView, scene: &Scene) -> Result<()> {
        let (width, height) = (view.frame.width, view.frame.height);
        let picture = png_from_rgb(width as usize, height as usize, &view.frame.to_rgb_bytes())?;
        write_atomically(&self.output, &picture)?;
        if let Some(path) = &self.yuv {
            write_atomically(path, &view.frame.planar_bytes())?;
        }
        if let Some(path) = &self.labels {
            write_atomically(path, &png_from_gray(width as usize, height as usize, &view.labels.classes)?)?;
        }
        if let Some(path) = &self.truth {
            let mut json = serde_json::to_string_pretty(&ViewTruth::new(view, scene))?;
            json.push('\n');
            write_atomically(path, json.as_bytes())?;
        }
        Ok(())
    }
}

/// What a rendered view shows: the viewer's pose, posture and head, the ball, the other robots and
/// the noise's seed (field frame, metres, radians).
#[derive(Debug, Clone)]
pub struct ViewRequest {
    /// The viewing robot's pose.
    pub robot_to_field: Isometry2<Robot, frames::Field>,
    /// Head angles tilt, pan, roll; `None` looks level.
    pub head: Option<[f64; 3]>,
    /// Body-centre height, metres.
    pub body_height: f64,
    /// Body pitch, positive nose down.
    pub body_angle: f64,
    /// The ball, if there is one.
    pub ball_in_field: Option<Point2<frames::Field>>,
    /// The other robots.
    pub robots: Vec<RobotPlacement>,
    /// Seed of the sensor noise.
    pub seed: u64,
}

impl ViewRequest {
    /// Renders the view on `field` with `parameters`; the scene is returned with it for its truth.
    pub fn render(&self, field: Field, parameters: RenderParameters) -> Result<(RenderedView, Scene)> {
        let head_geometry = HeadGeometry::default();
        let posture = BodyPosture::new(self.body_height, self.body_angle)?;
        let head = match self.head {
            Some([tilt, pan, roll]) => HeadAngles::new(tilt, pan, roll, &head_geometry),
            None => HeadAngles::level(&posture, &head_geometry),
        }
        .context("--head")?;
        let viewer = Viewer { robot_to_field: self.robot_to_field, posture, head };
        let scene = Scene::new(field, head_geometry, viewer, self.ball_in_field, self.robots.clone())?;
        let mut renderer = Renderer::new(parameters);
        let view = renderer.render(&scene, &mut Pcg64Mcg::seed_from_u64(self.seed));
        Ok((view, scene))
    }
}
