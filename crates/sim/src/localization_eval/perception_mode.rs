//! How the evaluated robot perceives: every camera frame rendered and run through the whole vision,
//! or the vision's reports drawn from the truth with the fitted noise.

use cmpack_aibo::{BodyPosture, HeadAngles, HeadGeometry};
use cmpack_field::Field;
use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::{Field as FieldFrame, Robot};
use cmpack_localization::ObservationModel;
use cmpack_vision::objects::Percepts;
use rand::Rng;

use crate::SimError;
use crate::perception::{ModelledPerception, PerceptionNoise, RenderedPerception};
use crate::render::{RenderParameters, Scene, Viewer};

/// Which perception the evaluation uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PerceptionKind {
    /// Rendered camera frames through the real vision.
    Rendered,
    /// Percepts drawn from the truth with the observation model's noise.
    Modelled,
}

/// The perception of one run, set up.
pub enum Perceiver {
    /// Renders, segments and detects.
    Rendered(Box<RenderedPerception>),
    /// Draws from the truth.
    Modelled(Box<ModelledPerception>),
}

impl Perceiver {
    /// The perception of `kind` on `field`; modelled perception draws the landmarks with `model`'s
    /// noise (the evaluation's field has no ball and no other robots).
    pub fn new(kind: PerceptionKind, field: &Field, model: ObservationModel) -> Result<Self, SimError> {
        Ok(match kind {
            PerceptionKind::Rendered => Perceiver::Rendered(Box::new(RenderedPerception::new(field)?)),
            PerceptionKind::Modelled => Perceiver::Modelled(Box::new(ModelledPerception::new(
                field,
                model,
                PerceptionNoise::default(),
                &RenderParameters::default().robot_appearance,
            ))),
        })
    }

    /// What a robot truly at `robot_to_field`, standing as `posture` with its head at `head`, perceives.
    pub fn perceive<R: Rng + ?Sized>(
        &mut self,
        field: &Field,
        head_geometry: &HeadGeometry,
        robot_to_field: Isometry2<Robot, FieldFrame>,
        posture: BodyPosture,
        head: HeadAngles,
        rng: &mut R,
    ) -> Result<Percepts, SimError> {
        let viewer = Viewer { robot_to_field, posture, head };
        let scene = Scene::new(field.clone(), head_geometry.clone(), viewer, None, Vec::new())?;
        match self {
            Perceiver::Rendered(vision) => vision.perceive(&scene, rng),
            Perceiver::Modelled(modelled) => Ok(modelled.perceive(&scene, rng)),
        }
    }
}
