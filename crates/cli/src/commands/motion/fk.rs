//! `cmpack fk`: the forward kinematics of one leg.

use anyhow::{Result, bail};
use clap::Args;
use cmpack_aibo::{Leg, LegJoint};
use cmpack_motion::{LegAngles, LegKinematics};

use super::body_argument::BodyArgs;
use super::leg_arguments::{parse_leg, parse_triple};
use crate::output::say;

/// Arguments of `cmpack fk`.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// The leg: lf, rf, lh or rh.
    #[arg(long, value_parser = parse_leg)]
    leg: Leg,
    /// Joint angles A,S,K (rotator, shoulder, knee), radians.
    #[arg(long, value_parser = parse_triple, allow_hyphen_values = true)]
    angles: [f64; 3],
    #[command(flatten)]
    body: BodyArgs,
}

/// Prints the paw position in the body frame; angles outside the joint limits are an error.
pub fn run(args: FkArgs) -> Result<()> {
    let kinematics = LegKinematics::new(args.leg, &args.body.load()?.legs);
    let angles = LegAngles::from_array(args.angles);
    for (joint, limit) in LegJoint::ALL.into_iter().zip(kinematics.limits()) {
        if let Err(error) = limit.check(&format!("{} {}", args.leg.name(), joint.name()), angles.joint(joint)) {
            bail!(error);
        }
    }
    let paw = kinematics.paw_in_body(angles);
    say!("x: {:.6}", paw.x);
    say!("y: {:.6}", paw.y);
    say!("z: {:.6}", paw.z);
    Ok(())
}
