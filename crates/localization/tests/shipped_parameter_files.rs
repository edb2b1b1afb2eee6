//! The parameter files in `config/localization/` hold exactly the built-in defaults.

use std::path::PathBuf;

use cmpack_localization::{MotionModel, ObservationModel, ParticleParameters, PcblParameters};

fn shipped(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/localization").join(name)
}

#[test]
fn every_shipped_file_holds_the_defaults() {
    assert_eq!(PcblParameters::from_toml_file(&shipped("pcbl.toml")).unwrap(), PcblParameters::default());
    assert_eq!(ParticleParameters::from_toml_file(&shipped("particles.toml")).unwrap(), ParticleParameters::default());
    assert_eq!(MotionModel::from_toml_file(&shipped("motion.toml")).unwrap(), MotionModel::default());
    assert_eq!(ObservationModel::from_toml_file(&shipped("observations.toml")).unwrap(), ObservationModel::default());
}

#[test]
fn a_bad_value_is_reported_at_its_line() {
    let directory = std::env::temp_dir().join(format!("cmpack-localization-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let path = directory.join("pcbl.toml");
    std::fs::write(&path, "teleport_gate = 4.0\n\nteleport_frames = 0\n").unwrap();
    let message = PcblParameters::from_toml_file(&path).unwrap_err().to_string();
    assert!(message.contains("pcbl.toml:3") && message.contains("teleport_frames"), "{message}");
    std::fs::write(&path, "[marker]\nrange = { fixed = 0.01, per_metre = 0.01 }\n").unwrap();
    let message = ObservationModel::from_toml_file(&path).unwrap_err().to_string();
    assert!(message.contains("missing field"), "{message}");
    std::fs::remove_dir_all(&directory).unwrap();
}
