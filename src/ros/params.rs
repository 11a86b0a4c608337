//! The node's parameters on the ROS side: the start-up values (defaults, params files, `-p`)
//! and the store that ros2-client's validator and set-action closures change.

use super::context::node_name;
use crate::params::{load_params_file, NodeParams, ParamsError, RosArgs};
use anyhow::Result;
use ros2_client::{Node, NodeOptions, ParameterValue};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use tracing::info;

/// The parameters from the defaults, `--params-file`s and `-p` overrides, in that order.
/// The map folders resolve as bundled files do ([`super::resource::find_resource`]): `maps`
/// is the current directory's, else the install's share folder's, else the source tree's.
pub fn initial_params(ros: &RosArgs, node: &str) -> Result<NodeParams, ParamsError> {
    let mut params = NodeParams::default();
    for file in &ros.params_files {
        let values = load_params_file(file, node)?;
        params.apply(&file.display().to_string(), &values)?;
    }
    params.apply("--ros-args -p", &ros.param_overrides(node))?;
    params.maps_dir = bundled(&params.maps_dir);
    params.map_dirs = params.map_dirs.iter().map(|d| bundled(d)).collect();
    Ok(params)
}

fn bundled(dir: &str) -> String {
    super::resource::find_resource(std::path::Path::new(dir)).display().to_string()
}

/// The parameters as `ros2 param set` changes them: validated there, picked up by the loop.
pub struct ParamStore {
    params: Mutex<NodeParams>,
    version: AtomicU64,
}

impl ParamStore {
    pub fn new(params: NodeParams) -> ParamStore {
        ParamStore { params: Mutex::new(params), version: AtomicU64::new(0) }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, NodeParams> {
        self.params.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    pub fn check(&self, name: &str, value: &ParameterValue) -> Result<(), String> {
        self.lock().check(name, value).map_err(|e| e.to_string())
    }

    pub fn set(&self, name: &str, value: &ParameterValue) -> Result<(), String> {
        self.lock().set(name, value).map_err(|e| e.to_string())?;
        self.version.fetch_add(1, Ordering::Release);
        Ok(())
    }

    /// The parameters now.
    pub fn snapshot(&self) -> NodeParams {
        self.lock().clone()
    }

    /// The parameters, when they changed since `seen` (which is updated).
    pub fn changed_since(&self, seen: &mut u64) -> Option<NodeParams> {
        let now = self.version.load(Ordering::Acquire);
        (now != *seen).then(|| {
            *seen = now;
            self.lock().clone()
        })
    }
}

/// The node, its parameters declared, validated and set through `store`.
pub fn make_node(
    context: &ros2_client::Context,
    namespace: &str,
    name: &str,
    params: &NodeParams,
    store: Arc<ParamStore>,
) -> Result<Node> {
    let (validator, setter) = (store.clone(), store);
    // ros2-client runs the set action for every declared value at creation: log only later sets.
    let ready = Arc::new(AtomicBool::new(false));
    let ready_in_setter = ready.clone();
    let options = params
        .values()
        .into_iter()
        .fold(NodeOptions::new().enable_rosout(true), |o, (n, v)| o.declare_parameter(n, v))
        .parameter_validator(Box::new(move |n, v| validator.check(n, v)))
        .parameter_set_action(Box::new(move |n, v| {
            let r = setter.set(n, v);
            if r.is_ok() && ready_in_setter.load(Ordering::Relaxed) {
                info!("parameter {n} = {}", show(v));
            }
            r
        }));
    let node = context.new_node(node_name(namespace, name)?, options).map_err(|e| anyhow::anyhow!("node: {e:?}"))?;
    ready.store(true, Ordering::Relaxed);
    Ok(node)
}

fn show(v: &ParameterValue) -> String {
    match v {
        ParameterValue::Double(d) => d.to_string(),
        ParameterValue::Integer(i) => i.to_string(),
        ParameterValue::String(s) => format!("{s:?}"),
        ParameterValue::Boolean(b) => b.to_string(),
        other => format!("{other:?}"),
    }
}
