//! Every TOML parameter file family, picked by the first byte, read through its own
//! `from_toml_file` (parsing and validation, as the commands read them): read or refused, never
//! a panic. The rest of the input is the file, written to a temporary file in memory (`/dev/shm`).
#![no_main]

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

/// Reads the file at a path as one parameter family, dropping the result.
type Reader = fn(&Path);

/// Every family, in a fixed order (the first byte, modulo their count, picks one).
const FAMILIES: &[Reader] = &[
    |path| drop(cmpack_agent::AgentParameters::from_toml_file(path)),
    |path| drop(cmpack_aibo::Ers210Body::from_toml_file(path)),
    |path| drop(cmpack_behavior::ChaserParameters::from_toml_file(path)),
    |path| drop(cmpack_behavior::potential_fields::PotentialParameters::from_toml_file(path)),
    |path| drop(cmpack_behavior::team_play::TeamPlayParameters::from_toml_file(path)),
    |path| drop(cmpack_field::Field::from_toml_file(path)),
    |path| drop(cmpack_localization::ParticleParameters::from_toml_file(path)),
    |path| drop(cmpack_localization::PcblParameters::from_toml_file(path)),
    |path| drop(cmpack_localization::MotionModel::from_toml_file(path)),
    |path| drop(cmpack_localization::ObservationModel::from_toml_file(path)),
    |path| drop(cmpack_motion::WalkParameters::from_toml_file(path)),
    |path| drop(cmpack_motion::WalkSettings::from_toml_file(path)),
    |path| drop(cmpack_motion::MotionSettings::from_toml_file(path)),
    |path| drop(cmpack_sim::NetworkParameters::from_toml_file(path)),
    |path| drop(cmpack_sim::localization_eval::LocalizationEvalParameters::from_toml_file(path)),
    |path| drop(cmpack_sim::physics::PhysicsParameters::from_toml_file(path)),
    |path| drop(cmpack_sim::render::RenderParameters::from_toml_file(path)),
    |path| drop(cmpack_sim::referee::RefereeParameters::from_toml_file(path)),
    |path| drop(cmpack_sim::perception::PerceptionNoise::from_toml_file(path)),
    |path| drop(cmpack_vision::objects::ObjectParameters::from_toml_file(path)),
    |path| drop(cmpack_vision::sonar::SonarParameters::from_toml_file(path)),
    |path| drop(cmpack_world::RadialParameters::from_toml_file(path)),
    |path| drop(cmpack_world::WorldParameters::from_toml_file(path)),
];

/// This fuzzing process's temporary file.
fn scratch_file() -> &'static PathBuf {
    static SCRATCH: OnceLock<PathBuf> = OnceLock::new();
    SCRATCH.get_or_init(|| {
        let folder = if Path::new("/dev/shm").is_dir() { PathBuf::from("/dev/shm") } else { std::env::temp_dir() };
        folder.join(format!("cmpack-fuzz-{}.toml", std::process::id()))
    })
}

fuzz_target!(|bytes: &[u8]| {
    let Some((&choice, file)) = bytes.split_first() else { return };
    std::fs::write(scratch_file(), file).expect("the scratch file can be written");
    FAMILIES[usize::from(choice) % FAMILIES.len()](scratch_file());
});
