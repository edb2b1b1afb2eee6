//! Forward and closed-form inverse kinematics of one leg, in the design's leg model:
//! `paw_in_body = shoulder + R_y(a) * R_x(s') * (u + R_y(k) * l)` with `s' = s` on the left and
//! `s' = -s` on the right (whose vectors are mirrored in y).
//!
//! The inverse follows the CMPack'02 report: the knee from `|p - shoulder|^2 = |u + R_y(k) l|^2`
//! and the shoulder from the y component, each the two roots of `a sin x + b cos x = d`, then the
//! rotator, the one root that matches both the x and the z component; roots outside the joint
//! limits are pruned and the solution nearest the current angles wins.

use cmpack_aibo::{JointLimit, Leg, LegGeometry};
use nalgebra::Vector3;

use crate::fast_atan2::fast_atan2;
use crate::ik_error::{IkError, UnreachableReason};
use crate::joint_range::JointRange;
use crate::leg_angles::LegAngles;
use crate::trig_equation::{SinCosEquation, UnitAngle};

/// A leg's kinematic model with everything the closed form needs precomputed.
#[derive(Debug, Clone, PartialEq)]
pub struct LegKinematics {
    leg: Leg,
    shoulder: Vector3<f64>,
    upper: Vector3<f64>,
    lower: Vector3<f64>,
    /// +1 left, -1 right: `s' = side * s`.
    side: f64,
    rotator: JointRange,
    shoulder_joint: JointRange,
    knee: JointRange,
    /// Knee equation: `(u.x l.z - u.z l.x) sin k + (u.x l.x + u.z l.z) cos k = |q|^2 / 2 - knee_offset`.
    knee_equation: SinCosEquation,
    knee_offset: f64,
}

impl LegKinematics {
    /// The model of `leg` from the body geometry.
    pub fn new(leg: Leg, geometry: &LegGeometry) -> Self {
        let vectors = geometry.vectors(leg);
        let (u, l) = (vectors.upper, vectors.lower);
        Self {
            leg,
            shoulder: vectors.shoulder,
            upper: u,
            lower: l,
            side: leg.side_sign(),
            rotator: JointRange::new(geometry.rotator),
            shoulder_joint: JointRange::new(geometry.shoulder),
            knee: JointRange::new(geometry.knee),
            knee_equation: SinCosEquation::new(u.x * l.z - u.z * l.x, u.x * l.x + u.z * l.z),
            knee_offset: (u.norm_squared() + l.norm_squared()) / 2.0 + u.y * l.y,
        }
    }

    /// The four legs' models, ordered like [`Leg::ALL`].
    pub fn all(geometry: &LegGeometry) -> [LegKinematics; 4] {
        Leg::ALL.map(|leg| LegKinematics::new(leg, geometry))
    }

    /// Which leg this models.
    pub fn leg(&self) -> Leg {
        self.leg
    }

    /// The rotator, shoulder and knee limits.
    pub fn limits(&self) -> [JointLimit; 3] {
        [self.rotator.limit(), self.shoulder_joint.limit(), self.knee.limit()]
    }

    /// True when every angle lies within its joint's limits.
    pub fn within_limits(&self, angles: LegAngles) -> bool {
        self.rotator.limit().contains(angles.rotator)
            && self.shoulder_joint.limit().contains(angles.shoulder)
            && self.knee.limit().contains(angles.knee)
    }

    /// Forward kinematics: the paw in the body frame for the given angles, metres.
    pub fn paw_in_body(&self, angles: LegAngles) -> Vector3<f64> {
        let (knee_sin, knee_cos) = angles.knee.sin_cos();
        let limb = self.limb(UnitAngle { cos: knee_cos, sin: knee_sin });
        let (shoulder_sin, shoulder_cos) = (self.side * angles.shoulder).sin_cos();
        let swung = rotate_x(limb, UnitAngle { cos: shoulder_cos, sin: shoulder_sin });
        let (rotator_sin, rotator_cos) = angles.rotator.sin_cos();
        self.shoulder
            + Vector3::new(
                swung.x * rotator_cos + swung.z * rotator_sin,
                swung.y,
                -swung.x * rotator_sin + swung.z * rotator_cos,
            )
    }

    /// Inverse kinematics: the joint angles within limits that put the paw at `paw_in_body`,
    /// the solution nearest `near` when there are several.
    pub fn inverse(&self, paw_in_body: Vector3<f64>, near: LegAngles) -> Result<LegAngles, IkError> {
        // The distance to `near` is only needed once a second solution turns up.
        let mut best: Option<(Option<f64>, LegAngles)> = None;
        self.for_each_solution(paw_in_body, |angles| match best {
            None => best = Some((None, angles)),
            Some((known_distance, best_angles)) => {
                let best_distance = known_distance.unwrap_or_else(|| best_angles.squared_distance(near));
                let distance = angles.squared_distance(near);
                best = Some(if distance < best_distance {
                    (Some(distance), angles)
                } else {
                    (Some(best_distance), best_angles)
                });
            }
        });
        best.map(|(_, angles)| angles).ok_or_else(|| self.unreachable(paw_in_body))
    }

    /// Every solution within the joint limits (at most four), in no particular order.
    pub fn solutions(&self, paw_in_body: Vector3<f64>) -> Result<Vec<LegAngles>, IkError> {
        let mut found = Vec::with_capacity(4);
        self.for_each_solution(paw_in_body, |angles| found.push(angles));
        if found.is_empty() { Err(self.unreachable(paw_in_body)) } else { Ok(found) }
    }

    /// The limb vector `u + R_y(k) l` for a knee angle.
    #[inline]
    fn limb(&self, knee: UnitAngle) -> Vector3<f64> {
        let l = self.lower;
        self.upper + Vector3::new(l.x * knee.cos + l.z * knee.sin, l.y, -l.x * knee.sin + l.z * knee.cos)
    }

    /// The knee roots of the distance equation for a shoulder-to-paw vector `q`.
    #[inline]
    fn knee_roots(&self, q: Vector3<f64>) -> Option<[UnitAngle; 2]> {
        self.knee_equation.roots(q.norm_squared() / 2.0 - self.knee_offset)
    }

    /// Calls `found` with each distinct solution within the limits (none for a non-finite target).
    fn for_each_solution(&self, paw_in_body: Vector3<f64>, mut found: impl FnMut(LegAngles)) {
        let q = paw_in_body - self.shoulder;
        let Some(knee_roots) = self.knee_roots(q) else { return };
        let knee_count = if knee_roots[0] == knee_roots[1] { 1 } else { 2 };
        // |q_xz|^2: the rotator's (cos, sin) are (dot, cross) divided by it.
        let rotator_scale = q.x * q.x + q.z * q.z;
        for knee in &knee_roots[..knee_count] {
            if !self.knee.contains_unit(*knee) {
                continue;
            }
            let limb = self.limb(*knee);
            let Some(swings) = SinCosEquation::new(-limb.z, limb.y).roots(q.y) else { continue };
            let swing_count = if swings[0] == swings[1] { 1 } else { 2 };
            let mut knee_angle = None;
            for swing in &swings[..swing_count] {
                let shoulder = UnitAngle { cos: swing.cos, sin: self.side * swing.sin };
                if !self.shoulder_joint.contains_unit(shoulder) {
                    continue;
                }
                let swung = rotate_x(limb, *swing);
                let (rotator_sin, rotator_cos) = (swung.z * q.x - swung.x * q.z, swung.x * q.x + swung.z * q.z);
                if !self.rotator.contains_scaled(rotator_cos, rotator_sin, rotator_scale) {
                    continue;
                }
                let knee_angle = *knee_angle.get_or_insert_with(|| self.knee.clamp(knee.angle()));
                found(LegAngles {
                    rotator: self.rotator.clamp(fast_atan2(rotator_sin, rotator_cos)),
                    shoulder: self.shoulder_joint.clamp(shoulder.angle()),
                    knee: knee_angle,
                });
            }
        }
    }

    /// Why `paw_in_body` has no solution within the limits.
    fn unreachable(&self, paw_in_body: Vector3<f64>) -> IkError {
        let q = paw_in_body - self.shoulder;
        let reason = if !paw_in_body.iter().all(|value| value.is_finite()) {
            UnreachableReason::NotFinite
        } else if let Some(knee_roots) = self.knee_roots(q) {
            let shoulder_reachable = knee_roots.iter().any(|knee| {
                let limb = self.limb(*knee);
                self.knee.contains_unit(*knee) && SinCosEquation::new(-limb.z, limb.y).roots(q.y).is_some()
            });
            let some_knee_within_limits = knee_roots.iter().any(|knee| self.knee.contains_unit(*knee));
            if some_knee_within_limits && !shoulder_reachable {
                UnreachableReason::SidewaysOffset
            } else {
                UnreachableReason::JointLimits
            }
        } else {
            let radius = self.knee_equation.amplitude();
            UnreachableReason::OutOfReach {
                distance: q.norm(),
                min_reach: (2.0 * (self.knee_offset - radius)).max(0.0).sqrt(),
                max_reach: (2.0 * (self.knee_offset + radius)).sqrt(),
            }
        };
        IkError { leg: self.leg, target: paw_in_body.into(), reason }
    }
}

/// `R_x(angle) * vector`.
#[inline]
fn rotate_x(vector: Vector3<f64>, angle: UnitAngle) -> Vector3<f64> {
    Vector3::new(vector.x, vector.y * angle.cos - vector.z * angle.sin, vector.y * angle.sin + vector.z * angle.cos)
}
