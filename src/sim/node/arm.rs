//! The simulated FR3 between the plant and the messages: controller commands in, plant
//! stepped by ticks with fault injection, joint states from inverse kinematics, messages out.
//! Pure: the caller brings the stamps.

use super::clock::TICK_S;
use super::fault::{ApproachCounter, Fault, SlideCounter, TravelCounter, Trigger, SPIKE_DURATION_S};
use crate::kinematics::{Fr3Model, KinematicsError, JOINT_NAMES};
use crate::msgs::{Header, JointState, PointStamped, PoseStamped, Time, Vector3, Wrench, WrenchStamped};
use crate::sim::{Plant, PlantError};
use nalgebra::{Isometry3, UnitQuaternion};

/// The frame of every message the simulator publishes: the FR3 base.
pub const BASE_FRAME: &str = "fr3_link0";

/// Stiffness before the first `ImpedanceSetpoint`: a held arm, stiff in translation (N/m),
/// then rotation (N·m/rad, ignored by the plant).
pub const HELD_STIFFNESS: [f64; 6] = [2000.0, 2000.0, 2000.0, 100.0, 100.0, 100.0];

/// A fault that has just fired.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultTrigger {
    pub fault: Fault,
    /// Simulated time of the trigger (s).
    pub time_s: f64,
}

/// Joint positions as last published, for velocities by differencing.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Published {
    q: [f64; 7],
    time_s: f64,
}

/// The simulated arm: plant, kinematic model and fault injection.
#[derive(Debug, Clone)]
pub struct SimArm {
    plant: Plant,
    model: Fr3Model,
    /// The latest inverse-kinematics solution (seed of the next one).
    q: [f64; 7],
    last_published: Option<Published>,
    equilibrium: Isometry3<f64>,
    stiffness: [f64; 6],
    approaches: ApproachCounter,
    travels: TravelCounter,
    slides: SlideCounter,
    fault: Option<Fault>,
    /// Index (0-based) of a joint the joint states leave out, once a JointMissing fault fired.
    missing_joint: Option<usize>,
    /// Plant time until which a timed JointMissing fault lasts.
    missing_joint_until_s: Option<f64>,
    /// Plant time until which a wrench gap lasts.
    wrench_gap_until_s: Option<f64>,
    /// Plant time until which a joint-state gap lasts.
    joint_gap_until_s: Option<f64>,
}

impl SimArm {
    /// An arm at joint positions `q0`, whose TCP must be the plant's initial TCP, held there
    /// with [`HELD_STIFFNESS`].
    pub fn new(mut plant: Plant, model: Fr3Model, q0: [f64; 7], fault: Option<Fault>) -> Result<Self, PlantError> {
        let equilibrium = plant.tcp();
        plant.set_equilibrium(equilibrium, HELD_STIFFNESS)?;
        Ok(SimArm {
            plant,
            model,
            q: q0,
            last_published: None,
            equilibrium,
            stiffness: HELD_STIFFNESS,
            approaches: ApproachCounter::default(),
            travels: TravelCounter::default(),
            slides: SlideCounter::default(),
            fault,
            missing_joint: None,
            missing_joint_until_s: None,
            wrench_gap_until_s: None,
            joint_gap_until_s: None,
        })
    }

    /// A new equilibrium pose (base frame), with the latest stiffness.
    pub fn set_equilibrium_pose(&mut self, pose: Isometry3<f64>) -> Result<(), PlantError> {
        self.plant.set_equilibrium(pose, self.stiffness)?;
        self.equilibrium = pose;
        Ok(())
    }

    /// A new stiffness (translational N/m, then rotational), with the latest pose.
    pub fn set_stiffness(&mut self, stiffness: [f64; 6]) -> Result<(), PlantError> {
        self.plant.set_equilibrium(self.equilibrium, stiffness)?;
        self.stiffness = stiffness;
        Ok(())
    }

    /// The stiffness in force.
    pub fn stiffness(&self) -> [f64; 6] {
        self.stiffness
    }

    /// Advances one tick ([`TICK_S`]); returns the fault when this tick's approach or travel
    /// fires it.
    pub fn tick(&mut self) -> Option<FaultTrigger> {
        self.plant.step(TICK_S);
        let t = self.plant.time_s();
        if self.wrench_gap_until_s.is_some_and(|until| t >= until) {
            self.wrench_gap_until_s = None;
            self.plant.set_wrench_dropout(false);
        }
        if self.joint_gap_until_s.is_some_and(|until| t >= until) {
            self.joint_gap_until_s = None;
        }
        if self.missing_joint_until_s.is_some_and(|until| t >= until) {
            self.missing_joint_until_s = None;
            self.missing_joint = None;
        }
        let (clearance_m, speed_toward_mps) = self.clearance();
        let normal = self.plant.truth().placement.normal();
        let v = self.plant.velocity_mps();
        let lateral_mps = (v - normal * normal.dot(&v)).norm();
        let approach = self.approaches.observe(clearance_m, speed_toward_mps).map(Trigger::Approach);
        let travel = self.travels.observe(clearance_m, lateral_mps).map(Trigger::Travel);
        let slide = self.slides.observe(clearance_m, lateral_mps).map(Trigger::Slide);
        let fault = self.fault.filter(|f| [approach, travel, slide].contains(&Some(f.trigger())))?;
        self.apply(fault);
        Some(FaultTrigger { fault, time_s: self.plant.time_s() })
    }

    /// The TCP's height above the face under it (m, negative in contact) and its speed
    /// towards that face (m/s).
    pub fn clearance(&self) -> (f64, f64) {
        let placement = self.plant.truth().placement;
        let p = self.plant.true_tcp().translation.vector.into();
        let face_m = self.plant.map().regions[self.plant.surface_region_under(&p)].height_m;
        let clearance_m = placement.map_point(&p).z - face_m;
        (clearance_m, -self.plant.velocity_mps().dot(&placement.normal()))
    }

    /// Approaches counted so far.
    pub fn approaches(&self) -> u32 {
        self.approaches.count()
    }

    /// Travels counted so far.
    pub fn travels(&self) -> u32 {
        self.travels.count()
    }

    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The controller low-passes its target and stiffness with this time constant
    /// ([`Plant::set_target_filter_s`]).
    pub fn set_target_filter_s(&mut self, tau_s: f64) {
        self.plant.set_target_filter_s(tau_s);
    }

    /// Applies `fault` now, whatever its trigger says (run-time injection, `~/inject`).
    pub fn apply(&mut self, fault: Fault) {
        match fault {
            Fault::WrenchDropout { .. } => self.plant.set_wrench_dropout(true),
            Fault::ForceSpike { magnitude_n, .. } => self.plant.inject_force_spike(magnitude_n, SPIKE_DURATION_S),
            Fault::JointMissing { joint, duration_s, .. } => {
                self.missing_joint = Some(usize::from(joint) - 1);
                self.missing_joint_until_s = duration_s.map(|d| self.plant.time_s() + d);
            }
            Fault::WrenchGap { duration_s, .. } => {
                self.plant.set_wrench_dropout(true);
                self.wrench_gap_until_s = Some(self.plant.time_s() + duration_s);
            }
            Fault::JointGap { duration_s, .. } => self.joint_gap_until_s = Some(self.plant.time_s() + duration_s),
        }
    }

    /// Whether a joint-state gap is on (no joint states are published).
    pub fn joint_states_paused(&self) -> bool {
        self.joint_gap_until_s.is_some()
    }

    /// The wrench sample of now, `None` during a dropout.
    pub fn wrench_message(&mut self, stamp: Time) -> Option<WrenchStamped> {
        let sample = self.plant.wrench()?;
        let wrench = Wrench { force: Vector3::from(sample.force_n), torque: Vector3::from(sample.torque_nm) };
        Some(WrenchStamped { header: Header::new(stamp, BASE_FRAME), wrench })
    }

    /// Solves the joints for the plant's TCP pose, seeded with the previous solution. On
    /// failure the previous joints stay (and are published).
    pub fn update_joints(&mut self) -> Result<(), KinematicsError> {
        self.q = self.model.inverse(&self.plant.tcp(), &self.q)?;
        Ok(())
    }

    /// The joint state of the latest solution; velocities by differencing with the previous
    /// published one (zero at first).
    pub fn joint_state_message(&mut self, stamp: Time) -> JointState {
        let now = Published { q: self.q, time_s: self.plant.time_s() };
        let velocity = match self.last_published {
            Some(last) if now.time_s > last.time_s => {
                let dt = now.time_s - last.time_s;
                (0..7).map(|i| (now.q[i] - last.q[i]) / dt).collect()
            }
            _ => vec![0.0; 7],
        };
        self.last_published = Some(now);
        let kept = |i: &usize| Some(*i) != self.missing_joint;
        JointState {
            header: Header::new(stamp, BASE_FRAME),
            name: (0..7).filter(kept).map(|i| JOINT_NAMES[i].to_string()).collect(),
            position: (0..7).filter(kept).map(|i| now.q[i]).collect(),
            velocity: (0..7).filter(kept).map(|i| velocity[i]).collect(),
            effort: Vec::new(),
        }
    }

    /// The TCP pose the arm measures (franka's `current_pose`): the plant's TCP, base frame.
    pub fn current_pose_message(&self, stamp: Time) -> PoseStamped {
        PoseStamped { header: Header::new(stamp, BASE_FRAME), pose: self.plant.tcp().into() }
    }

    /// Ground truth: the hole centre (on the goal face), base frame.
    pub fn true_hole_message(&self, stamp: Time) -> PointStamped {
        PointStamped { header: Header::new(stamp, BASE_FRAME), point: self.plant.truth().hole_center.into() }
    }

    /// Ground truth: the map origin and the object's true orientation (yaw error included).
    pub fn true_map_pose_message(&self, stamp: Time) -> PoseStamped {
        let placement = self.plant.truth().placement;
        let rotation = UnitQuaternion::from_rotation_matrix(&placement.true_base_from_map());
        let pose = Isometry3::from_parts(placement.map_origin.coords.into(), rotation);
        PoseStamped { header: Header::new(stamp, BASE_FRAME), pose: pose.into() }
    }
}
