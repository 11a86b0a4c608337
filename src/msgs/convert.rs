//! Conversions between the message mirrors and nalgebra.

use super::{Point, Pose, Quaternion, Vector3, Wrench};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3 as NVector3};

/// How far from 1 the norm of a received quaternion may be before it is refused.
/// Generous enough for float32 round trips and hand-typed goals (`0.7071`), tight enough to
/// catch a non-rotation.
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

/// A quaternion that is not a rotation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QuaternionError {
    #[error("quaternion (x {x}, y {y}, z {z}, w {w}) has a non-finite component")]
    NonFinite { x: f64, y: f64, z: f64, w: f64 },
    #[error("quaternion (x {x}, y {y}, z {z}, w {w}) has norm {norm}, not 1 (tolerance {QUATERNION_NORM_TOLERANCE})")]
    NotUnit { x: f64, y: f64, z: f64, w: f64, norm: f64 },
}

impl Quaternion {
    /// The rotation, under the SPEC's goal rule: all zeros is the identity (an unset
    /// field); otherwise the quaternion must be finite and of unit norm within
    /// [`QUATERNION_NORM_TOLERANCE`], and is then renormalized.
    pub fn to_unit(&self) -> Result<UnitQuaternion<f64>, QuaternionError> {
        let Quaternion { x, y, z, w } = *self;
        if [x, y, z, w].iter().any(|c| !c.is_finite()) {
            return Err(QuaternionError::NonFinite { x, y, z, w });
        }
        if [x, y, z, w] == [0.0; 4] {
            return Ok(UnitQuaternion::identity());
        }
        let q = nalgebra::Quaternion::new(w, x, y, z);
        let norm = q.norm();
        if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
            return Err(QuaternionError::NotUnit { x, y, z, w, norm });
        }
        Ok(UnitQuaternion::from_quaternion(q))
    }
}

impl From<UnitQuaternion<f64>> for Quaternion {
    fn from(q: UnitQuaternion<f64>) -> Self {
        Quaternion { x: q.i, y: q.j, z: q.k, w: q.w }
    }
}

impl From<Point> for Point3<f64> {
    fn from(p: Point) -> Self {
        Point3::new(p.x, p.y, p.z)
    }
}

impl From<Point3<f64>> for Point {
    fn from(p: Point3<f64>) -> Self {
        Point { x: p.x, y: p.y, z: p.z }
    }
}

impl From<Vector3> for NVector3<f64> {
    fn from(v: Vector3) -> Self {
        NVector3::new(v.x, v.y, v.z)
    }
}

impl From<NVector3<f64>> for Vector3 {
    fn from(v: NVector3<f64>) -> Self {
        Vector3 { x: v.x, y: v.y, z: v.z }
    }
}

impl Pose {
    /// The rigid transform, with [`Quaternion::to_unit`]'s checks on the orientation.
    pub fn to_isometry(&self) -> Result<Isometry3<f64>, QuaternionError> {
        let rotation = self.orientation.to_unit()?;
        let p = self.position;
        Ok(Isometry3::from_parts(Translation3::new(p.x, p.y, p.z), rotation))
    }
}

impl From<Isometry3<f64>> for Pose {
    fn from(iso: Isometry3<f64>) -> Self {
        Pose { position: Point3::from(iso.translation.vector).into(), orientation: iso.rotation.into() }
    }
}

impl Wrench {
    /// Force (N) and torque (N·m) as nalgebra vectors.
    pub fn to_vectors(&self) -> (NVector3<f64>, NVector3<f64>) {
        (self.force.into(), self.torque.into())
    }
}
