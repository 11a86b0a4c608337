//! The controller profile's stiffness calls ([`crate::params::controller`]): made for the
//! driver's `Output::Stiffness`, answered to it as `Input::StiffnessAck`.

use super::context::{action_service_qos, resolve};
use crate::msgs::{SetCartesianStiffnessRequest, SetCartesianStiffnessResponse};
use crate::params::controller::{Profile, StiffnessCall};
use anyhow::Result;
use ros2_client::rcl_interfaces::{SetParametersRequest, SetParametersResponse};
use ros2_client::{Client, Node, Parameter, ParameterValue, ServiceMapping, ServiceTypeName};
use std::time::Duration;

/// A client for the profile's stiffness call.
pub enum StiffnessClient {
    /// Stiffness travels in the setpoints: nothing to call.
    InSetpoint,
    Franka {
        client: Client<SetCartesianStiffnessRequest, SetCartesianStiffnessResponse>,
        service: String,
    },
    Parameters {
        client: Client<SetParametersRequest, SetParametersResponse>,
        names: [&'static str; 6],
        service: String,
    },
}

impl StiffnessClient {
    /// The client `profile` needs, made at start-up (discovery matches it before a goal).
    pub fn open(node: &mut Node, profile: &Profile) -> Result<StiffnessClient> {
        let qos = action_service_qos();
        let dds = |e| anyhow::anyhow!("stiffness client: {e:?}");
        Ok(match &profile.stiffness {
            StiffnessCall::InSetpoint => StiffnessClient::InSetpoint,
            StiffnessCall::FrankaService { service } => {
                let name = resolve(service, "/", "touch_locator")?;
                let ty = ServiceTypeName::new("franka_msgs", "SetCartesianStiffness");
                let client = node.create_client(ServiceMapping::Enhanced, &name, &ty, qos.clone(), qos).map_err(dds)?;
                StiffnessClient::Franka { client, service: name.to_string() }
            }
            StiffnessCall::Parameters { node: target, names } => {
                let name = resolve(&format!("{target}/set_parameters"), "/", "touch_locator")?;
                let ty = ServiceTypeName::new("rcl_interfaces", "SetParameters");
                let client = node.create_client(ServiceMapping::Enhanced, &name, &ty, qos.clone(), qos).map_err(dds)?;
                StiffnessClient::Parameters { client, names: *names, service: name.to_string() }
            }
        })
    }

    /// Sets `stiffness` (x, y, z, rx, ry, rz): `Ok` when the controller took it, else the
    /// controller's reason (or why the call failed). Gives up after `timeout`.
    pub async fn call(&self, stiffness: [f64; 6], timeout: Duration) -> Result<(), String> {
        let answer = async {
            match self {
                StiffnessClient::InSetpoint => Ok(()),
                StiffnessClient::Franka { client, service } => {
                    let req = SetCartesianStiffnessRequest { cartesian_stiffness: stiffness };
                    let resp = client.async_call_service(req).await.map_err(|e| format!("{service}: {e:?}"))?;
                    if resp.success {
                        Ok(())
                    } else {
                        Err(resp.error)
                    }
                }
                StiffnessClient::Parameters { client, names, service } => {
                    let parameter = names
                        .iter()
                        .zip(stiffness)
                        .map(|(n, k)| Parameter { name: n.to_string(), value: ParameterValue::Double(k) }.into())
                        .collect();
                    let resp = client
                        .async_call_service(SetParametersRequest { parameter })
                        .await
                        .map_err(|e| format!("{service}: {e:?}"))?;
                    if resp.results.len() != names.len() {
                        return Err(format!("{} results for {} parameters", resp.results.len(), names.len()));
                    }
                    match resp.results.iter().zip(names).find(|(r, _)| !r.successful) {
                        Some((r, n)) => Err(format!("`{n}`: {}", r.reason)),
                        None => Ok(()),
                    }
                }
            }
        };
        tokio::time::timeout(timeout, answer).await.unwrap_or_else(|_| Err(format!("no answer within {timeout:?}")))
    }
}
