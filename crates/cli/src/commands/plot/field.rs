//! `cmpack plot field`: the contour plot of a supporter's potential field (the CMPack'02 report's
//! Figure 10 for the offensive supporter, Figure 11 for the defensive one), computed by the live
//! code over a scene given on the command line, with a descent down it if a start is given.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use cmpack_behavior::potential_fields::{
    Descent, DescentEnd, PotentialParameters, PotentialScene, SceneObject, SupporterPotential, SupporterRole,
};
use cmpack_field::Field;
use cmpack_geometry::Point2;
use cmpack_geometry::frames::Field as FieldFrame;

use crate::figure::{Figure, png_figure, png_or_svg_figure};
use crate::output::{PNG_OR_SVG, check_output_path, check_picture_path, say, write_atomically};
use crate::potential_picture::{PotentialPicture, SIZE};
use crate::values::parse_field_point;
use cmpack_behavior::potential_fields::PotentialGrid;

/// The side of the cells the potential is sampled in for the picture, metres.
const GRID_SPACING: f64 = 0.01;

/// Draws a supporter's potential field. Positions are metres in the field frame of the supporter's
/// team: origin at the centre spot, +x towards the goal it attacks, +y to the left.
#[derive(Debug, Args)]
pub struct FieldPlotArgs {
    /// Whose potential: the offensive or the defensive supporter.
    #[arg(long, value_name = "offensive|defensive", value_parser = parse_role)]
    role: SupporterRole,
    /// The ball, X,Y.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_field_point)]
    ball: Point2<FieldFrame>,
    /// The primary attacker, X,Y.
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_field_point)]
    attacker: Option<Point2<FieldFrame>>,
    /// Another teammate, X,Y; repeat for more.
    #[arg(long = "teammate", value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_field_point)]
    teammates: Vec<Point2<FieldFrame>>,
    /// Descends the potential from X,Y and draws the path.
    #[arg(long = "from", value_name = "X,Y", allow_hyphen_values = true, value_parser = parse_field_point)]
    start: Option<Point2<FieldFrame>>,
    /// The potential fields' constants (TOML; see config/behavior/potential_fields.toml) instead of the built-in ones.
    #[arg(long, value_name = "FILE.toml")]
    params: Option<PathBuf>,
    /// A field file (TOML) instead of the built-in field.
    #[arg(long, value_name = "FIELD.toml")]
    field: Option<PathBuf>,
    /// The picture, PNG or SVG.
    #[arg(short = 'o', long = "output", value_name = "FIG.png|FIG.svg")]
    output: PathBuf,
}

fn parse_role(text: &str) -> Result<SupporterRole, String> {
    SupporterRole::from_name(text).ok_or_else(|| format!("`{text}` is not a supporter role (offensive or defensive)"))
}

impl FieldPlotArgs {
    /// Samples the potential, descends it if asked, draws the picture and prints what it shows.
    pub fn run(self) -> Result<()> {
        check_picture_path(&self.output, "-o", PNG_OR_SVG)?;
        check_output_path(&self.output, "-o")?;
        let field = match &self.field {
            Some(path) => Field::from_toml_file(path).context("--field")?,
            None => Field::default(),
        };
        let parameters = match &self.params {
            Some(path) => PotentialParameters::from_toml_file(path).context("--params")?,
            None => PotentialParameters::default(),
        };
        let scene = SupporterScene {
            role: self.role,
            ball: self.ball,
            attacker: self.attacker,
            teammates: self.teammates,
            start: self.start,
        };
        let sampled = scene.sample(&field, &parameters)?;
        let bytes = png_or_svg_figure(&scene.picture(&field, &sampled), SIZE, &self.output, "-o")?;
        write_atomically(&self.output, &bytes)?;
        if let Some(((x, y), value)) = sampled.grid.lowest() {
            say!("lowest on the {GRID_SPACING} m grid: {value:.4} at ({x:.3}, {y:.3}) m");
        }
        if let Some(descent) = sampled.descent {
            let (start, end) = (descent.path()[0], descent.end_point());
            let ending = match descent.end() {
                DescentEnd::LocalMinimum { step } => {
                    format!("a local minimum (nothing sampled {step:.4} m around is lower)")
                }
                DescentEnd::IterationLimit => "the iteration limit, not a minimum".to_owned(),
            };
            say!(
                "descent from ({:.3}, {:.3}): {} steps to ({:.3}, {:.3}) m, potential {:.4}, {ending}",
                start.x,
                start.y,
                descent.path().len() - 1,
                end.x,
                end.y,
                descent.end_potential()
            );
        }
        say!("figure: {}", self.output.display());
        Ok(())
    }
}

/// A scene a supporter's potential is drawn over, field frame of its team, metres.
#[derive(Debug, Clone)]
pub struct SupporterScene {
    /// Whose potential.
    pub role: SupporterRole,
    /// The ball.
    pub ball: Point2<FieldFrame>,
    /// The primary attacker.
    pub attacker: Option<Point2<FieldFrame>>,
    /// The other teammates.
    pub teammates: Vec<Point2<FieldFrame>>,
    /// Where a descent starts, if one is drawn.
    pub start: Option<Point2<FieldFrame>>,
}

/// The potential sampled over the carpet, and the descent down it if the scene has a start.
pub struct SampledPotential {
    grid: PotentialGrid,
    descent: Option<Descent>,
}

impl SupporterScene {
    /// The scene of the README's pictures of Figures 10 and 11: the attacker just behind the ball
    /// left of centre, the goalie in its goal, and the supporter coming from the far side of the
    /// field (the offensive one from behind on the left, the defensive one from ahead on the right).
    pub fn report_example(role: SupporterRole) -> Self {
        let start = match role {
            SupporterRole::Offensive => Point2::new(-1.5, 1.0),
            SupporterRole::Defensive => Point2::new(1.5, -1.0),
        };
        Self {
            role,
            ball: Point2::new(0.5, 0.6),
            attacker: Some(Point2::new(0.35, 0.6)),
            teammates: vec![Point2::new(-2.05, 0.1)],
            start: Some(start),
        }
    }

    /// The report's figure of this scene's potential with its descent, as PNG bytes.
    pub fn png(&self) -> Result<Vec<u8>> {
        let field = Field::default();
        let sampled = self.sample(&field, &PotentialParameters::default())?;
        png_figure(SIZE.0, SIZE.1, |root| self.picture(&field, &sampled).draw(root))
    }

    /// Samples the potential over `field` and descends it from the start; an object off the carpet
    /// is an error naming the option that placed it.
    pub fn sample(&self, field: &Field, parameters: &PotentialParameters) -> Result<SampledPotential> {
        let scene = PotentialScene::new(field, self.ball, self.attacker, self.teammates.clone())
            .map_err(|error| anyhow::anyhow!("{}: {error}", self.option_naming(error.object)))?;
        if let Some(start) = self.start
            && !field.contains(start.x, start.y)
        {
            bail!("--from {},{}: the start is not on the carpet", start.x, start.y);
        }
        let potential = SupporterPotential { role: self.role, parameters, scene: &scene };
        let grid = PotentialGrid::sample(field, GRID_SPACING, |point| potential.at(point));
        let descent = self.start.map(|start| potential.descend_from(start));
        Ok(SampledPotential { grid, descent })
    }

    /// The picture of `sampled` over `field`.
    pub fn picture<'a>(&self, field: &'a Field, sampled: &'a SampledPotential) -> PotentialPicture<'a> {
        PotentialPicture {
            title: self.title(),
            caption: "darker is lower; field frame: the attacked goal at +x (right), the own goal at -x".to_owned(),
            field,
            grid: &sampled.grid,
            ball: (self.ball.x, self.ball.y),
            attacker: self.attacker.map(|attacker| (attacker.x, attacker.y)),
            teammates: self.teammates.iter().map(|teammate| (teammate.x, teammate.y)).collect(),
            descent: sampled
                .descent
                .as_ref()
                .map(|descent| descent.path().iter().map(|point| (point.x, point.y)).collect()),
        }
    }

    /// The figure's title: whose potential, and which of the report's figures it is.
    fn title(&self) -> String {
        let (whose, figure) = match self.role {
            SupporterRole::Offensive => ("Offensive", 10),
            SupporterRole::Defensive => ("Defensive", 11),
        };
        format!("{whose} supporter potential field (CMPack'02 report, Figure {figure}), from the live code")
    }

    /// The option and value that placed `object`, for an error.
    fn option_naming(&self, object: SceneObject) -> String {
        let written = |point: Point2<FieldFrame>| format!("{},{}", point.x, point.y);
        match object {
            SceneObject::Ball => format!("--ball {}", written(self.ball)),
            SceneObject::Attacker => format!("--attacker {}", self.attacker.map(written).unwrap_or_default()),
            SceneObject::Teammate(index) => {
                format!("--teammate {}", self.teammates.get(index).copied().map(written).unwrap_or_default())
            }
        }
    }
}
