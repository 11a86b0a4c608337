//! ROS 2 params files (`--params-file`), as rcl reads them:
//!
//! ```yaml
//! /**:                      # every node; `*` is one name token, `**` any number
//!   ros__parameters: {use_sim_time: false}
//! touch_locator:            # the node /touch_locator
//!   ros__parameters:
//!     sigma_d: 0.2
//! robot:                    # nested keys are namespaces: the node /robot/touch_locator
//!   touch_locator:
//!     ros__parameters: {n_d: 30}
//! ```
//! Keys without a leading `/` are taken from the root namespace. Sections for other nodes
//! are skipped; in a matching section every parameter must be one of this node's.

use super::{spec, yaml_to_value, ParamsError, BUILTIN_PARAMETERS};
use ros2_client::ParameterValue;
use serde_yaml::{Mapping, Value};
use std::path::Path;

const PARAMETERS_KEY: &str = "ros__parameters";
/// Namespace nesting deeper than this is taken for a malformed file.
const MAX_DEPTH: usize = 32;

/// The parameters `path` sets for node `node_name` (a bare name is in the root namespace,
/// or give the fully qualified `/ns/name`), in file order; later entries win. Errors name
/// the file and the parameter or key.
pub fn load_params_file(path: impl AsRef<Path>, node_name: &str) -> Result<Vec<(String, ParameterValue)>, ParamsError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    load(path, &file, node_name).map_err(|reason| {
        let reason = reason.strip_prefix(&format!("{file}: ")).map_or(reason.clone(), str::to_string);
        ParamsError::File { file: file.clone(), reason }
    })
}

/// The parameters a params file's `text` sets for `node_name`, as [`load_params_file`] reads
/// them from a file; `file` names it in errors.
pub fn params_from_text(text: &str, file: &str, node_name: &str) -> Result<Vec<(String, ParameterValue)>, ParamsError> {
    parse(text, file, node_name).map_err(|reason| {
        let reason = reason.strip_prefix(&format!("{file}: ")).map_or(reason.clone(), str::to_string);
        ParamsError::File { file: file.to_string(), reason }
    })
}

fn load(path: &Path, file: &str, node_name: &str) -> Result<Vec<(String, ParameterValue)>, String> {
    // A regular file of a params file's size (a FIFO or /dev/zero cannot hold the start-up).
    let bytes = crate::map::read_capped(path, crate::map::MAX_YAML_BYTES).map_err(|e| format!("{file}: {e}"))?;
    let text = String::from_utf8(bytes).map_err(|_| format!("{file}: not UTF-8 text"))?;
    parse(&text, file, node_name)
}

fn parse(text: &str, file: &str, node_name: &str) -> Result<Vec<(String, ParameterValue)>, String> {
    let file = file.to_string();
    crate::map::check_yaml_nesting(text).map_err(|e| format!("{file}: not a params file: {e}"))?;
    let root: Value = serde_yaml::from_str(text).map_err(|e| format!("{file}: not YAML: {e}"))?;
    let Value::Mapping(root) = root else {
        return Err(format!("{file}: expected a mapping of node names at the top"));
    };
    let fqn: Vec<&str> = node_name.split('/').filter(|t| !t.is_empty()).collect();
    let mut out = Vec::new();
    walk(&file, &root, &mut Vec::new(), &fqn, &mut out)?;
    Ok(out)
}

fn key_str<'a>(file: &str, key: &'a Value) -> Result<&'a str, String> {
    key.as_str().ok_or_else(|| format!("{file}: key {key:?} is not a string"))
}

/// Descends namespace keys until `ros__parameters`.
fn walk(
    file: &str,
    map: &Mapping,
    path: &mut Vec<String>,
    fqn: &[&str],
    out: &mut Vec<(String, ParameterValue)>,
) -> Result<(), String> {
    if path.len() > MAX_DEPTH {
        return Err(format!("{file}: namespaces nested deeper than {MAX_DEPTH} at `/{}`", path.join("/")));
    }
    for (key, value) in map {
        let key = key_str(file, key)?;
        if key == PARAMETERS_KEY {
            let Value::Mapping(params) = value else {
                return Err(format!("{file}: `/{}/{PARAMETERS_KEY}` must be a mapping", path.join("/")));
            };
            let pattern: Vec<&str> = path.iter().map(String::as_str).collect();
            if matches(&pattern, fqn) {
                flatten(file, params, "", &fqn.join("/"), out)?;
            }
            continue;
        }
        let Value::Mapping(inner) = value else {
            return Err(format!(
                "{file}: `/{}` is not a node or namespace (no `{PARAMETERS_KEY}` under it)",
                path.iter().map(String::as_str).chain([key]).collect::<Vec<_>>().join("/")
            ));
        };
        let pushed = key.split('/').filter(|t| !t.is_empty()).count();
        path.extend(key.split('/').filter(|t| !t.is_empty()).map(String::from));
        walk(file, inner, path, fqn, out)?;
        path.truncate(path.len() - pushed);
    }
    Ok(())
}

/// Whether a node-name pattern (tokens; `*` one token, `**` zero or more) matches the name.
fn matches(pattern: &[&str], name: &[&str]) -> bool {
    match (pattern.first(), name.first()) {
        (None, None) => true,
        (Some(&"**"), _) => matches(&pattern[1..], name) || (!name.is_empty() && matches(pattern, &name[1..])),
        (Some(&p), Some(&n)) => (p == "*" || p == n) && matches(&pattern[1..], &name[1..]),
        _ => false,
    }
}

/// Parameters, nested mappings giving dotted names, each checked to be one of the node's.
fn flatten(
    file: &str,
    params: &Mapping,
    prefix: &str,
    node: &str,
    out: &mut Vec<(String, ParameterValue)>,
) -> Result<(), String> {
    for (key, value) in params {
        let name = format!("{prefix}{}", key_str(file, key)?);
        if let Value::Mapping(inner) = value {
            flatten(file, inner, &format!("{name}."), node, out)?;
            continue;
        }
        if spec(&name).is_none() && !BUILTIN_PARAMETERS.contains(&name.as_str()) {
            return Err(format!("{file}: parameter `{name}`: not a parameter of node /{node}"));
        }
        let value = yaml_to_value(value).map_err(|e| format!("{file}: parameter `{name}`: {e}"))?;
        out.push((name, value));
    }
    Ok(())
}
