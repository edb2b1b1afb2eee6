//! Building the localization filters from the command line: which filter, and the parameter files
//! of the field, the observation and motion models and each filter.

use std::path::PathBuf;

use crate::values::whole_number;
use anyhow::Result;
use clap::{Args, ValueEnum};
use cmpack_field::Field;
use cmpack_localization::{
    Localizer, MotionModel, ObservationModel, ParticleFilter, ParticleParameters, Pcbl, PcblParameters, Start,
};

/// The localization filters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FilterKind {
    /// Probabilistic Constraint-Based Landmark Localization, the CMPack'02 report's filter.
    Pcbl,
    /// Monte Carlo localization with sensor resetting.
    Particles,
}

impl FilterKind {
    /// The name used in reports (`pcbl`, `particles`).
    pub fn name(self) -> &'static str {
        match self {
            FilterKind::Pcbl => "pcbl",
            FilterKind::Particles => "particles",
        }
    }
}

/// The parameter files of localization.
#[derive(Debug, Args)]
pub struct LocalizationSetupArgs {
    /// Particles of the particle filter, 1 to 1000000 [default: particles.toml's, 500].
    #[arg(long, allow_hyphen_values = true, value_parser = whole_number::<u32>(1, 1_000_000))]
    particles: Option<u32>,
    /// Field file (TOML) instead of the built-in field.
    #[arg(long, value_name = "FIELD.toml")]
    field: Option<PathBuf>,
    /// Observation model (TOML) instead of the shipped fit (config/localization/observations.toml).
    #[arg(long, value_name = "OBSERVATIONS.toml")]
    observation_model: Option<PathBuf>,
    /// Odometry noise model (TOML) instead of the built-in one (config/localization/motion.toml).
    #[arg(long, value_name = "MOTION.toml")]
    motion_model: Option<PathBuf>,
    /// PCBL's constants (TOML) instead of the built-in ones (config/localization/pcbl.toml).
    #[arg(long, value_name = "PCBL.toml")]
    pcbl_parameters: Option<PathBuf>,
    /// The particle filter's constants (TOML) instead of the built-in ones (config/localization/particles.toml).
    #[arg(long, value_name = "PARTICLES.toml")]
    particle_parameters: Option<PathBuf>,
}

/// Everything a filter is built from, read and checked.
#[derive(Debug, Clone)]
pub struct LocalizationSetup {
    /// The field.
    pub field: Field,
    /// The observation model.
    pub observation_model: ObservationModel,
    /// The odometry noise model.
    pub motion_model: MotionModel,
    /// PCBL's constants.
    pub pcbl: PcblParameters,
    /// The particle filter's constants.
    pub particles: ParticleParameters,
}

impl LocalizationSetupArgs {
    /// Refuses `--particles` and `--particle-parameters` when only PCBL runs: they would be ignored.
    pub fn check_used_by(&self, runs_particles: bool) -> Result<()> {
        if !runs_particles && (self.particles.is_some() || self.particle_parameters.is_some()) {
            anyhow::bail!(
                "--particles and --particle-parameters apply to the particle filter only (--filter particles)"
            );
        }
        Ok(())
    }

    /// Reads every file given, the built-in defaults for the rest.
    pub fn load(&self) -> Result<LocalizationSetup> {
        let field = match &self.field {
            Some(path) => Field::from_toml_file(path)?,
            None => Field::default(),
        };
        let observation_model = match &self.observation_model {
            Some(path) => ObservationModel::from_toml_file(path)?,
            None => ObservationModel::default(),
        };
        let motion_model = match &self.motion_model {
            Some(path) => MotionModel::from_toml_file(path)?,
            None => MotionModel::default(),
        };
        let pcbl = match &self.pcbl_parameters {
            Some(path) => PcblParameters::from_toml_file(path)?,
            None => PcblParameters::default(),
        };
        let mut particles = match &self.particle_parameters {
            Some(path) => ParticleParameters::from_toml_file(path)?,
            None => ParticleParameters::default(),
        };
        if let Some(count) = self.particles {
            particles.particles = count as usize;
        }
        Ok(LocalizationSetup { field, observation_model, motion_model, pcbl, particles })
    }
}

impl LocalizationSetup {
    /// A filter of `kind` starting from `start`; `seed` drives the particle filter's random stream.
    pub fn filter(&self, kind: FilterKind, start: Start, seed: u64) -> Box<dyn Localizer + Send> {
        match kind {
            FilterKind::Pcbl => {
                Box::new(Pcbl::new(&self.field, self.observation_model, self.motion_model, self.pcbl, start))
            }
            FilterKind::Particles => Box::new(ParticleFilter::new(
                &self.field,
                self.observation_model,
                self.motion_model,
                self.particles,
                start,
                seed,
            )),
        }
    }
}
