//! `cmpack ik`: the closed-form IK of one leg.

use anyhow::Result;
use clap::Args;
use cmpack_aibo::Leg;
use cmpack_motion::{LegAngles, LegKinematics};
use nalgebra::Vector3;

use super::body_argument::BodyArgs;
use super::leg_arguments::{parse_leg, parse_triple};
use crate::output::say;

/// Arguments of `cmpack ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// The leg: lf, rf, lh or rh.
    #[arg(long, value_parser = parse_leg)]
    leg: Leg,
    /// Paw target X,Y,Z in the body frame, metres.
    #[arg(long, value_parser = parse_triple, allow_hyphen_values = true)]
    target: [f64; 3],
    /// Current angles A,S,K (rotator, shoulder, knee), radians: the nearest solution wins.
    #[arg(long, value_parser = parse_triple, allow_hyphen_values = true, default_value = "0,0,0")]
    near: [f64; 3],
    #[command(flatten)]
    body: BodyArgs,
}

/// Prints the joint angles, or fails with why the target is unreachable.
pub fn run(args: IkArgs) -> Result<()> {
    let kinematics = LegKinematics::new(args.leg, &args.body.load()?.legs);
    let angles = kinematics.inverse(Vector3::from(args.target), LegAngles::from_array(args.near))?;
    say!("rotator: {:.6}", angles.rotator);
    say!("shoulder: {:.6}", angles.shoulder);
    say!("knee: {:.6}", angles.knee);
    Ok(())
}
