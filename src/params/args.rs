//! The ROS 2 command-line conventions (rcl's `--ros-args`), which ros2-client does not parse.

use ros2_client::ParameterValue;
use serde_yaml::Value;
use std::path::PathBuf;

/// `-p [node:]name:=value`.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamOverride {
    /// Only for this node name, when given.
    pub node: Option<String>,
    pub name: String,
    pub value: ParameterValue,
}

/// `-r [node:]from:=to`; `__ns` and `__node` are remaps of those names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Remap {
    /// Only for this node name, when given.
    pub node: Option<String>,
    pub from: String,
    pub to: String,
}

/// What the command line says, ROS parts separated from the program's own arguments.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RosArgs {
    /// Arguments outside `--ros-args … [--]`, in order, for the program's own parser.
    pub user_args: Vec<String>,
    /// `-p` overrides in order; later ones win.
    pub params: Vec<ParamOverride>,
    /// `--params-file` files in order; later ones win, `-p` wins over all files.
    pub params_files: Vec<PathBuf>,
    /// `-r` rules in order; the first matching rule applies.
    pub remaps: Vec<Remap>,
    /// `--log-level` values (`LEVEL` or `logger:=LEVEL`).
    pub log_levels: Vec<String>,
    /// `-e/--enclave` (security, accepted and unused).
    pub enclave: Option<String>,
}

fn applies(filter: &Option<String>, node: &str) -> bool {
    filter.as_deref().is_none_or(|n| n == node)
}

impl RosArgs {
    /// The node name after `__node:=`, else `default`.
    pub fn node_name<'a>(&'a self, default: &'a str) -> &'a str {
        self.special("__node", default).unwrap_or(default)
    }

    /// The namespace after `__ns:=` (absolute), else `/`.
    pub fn namespace(&self, node: &str) -> &str {
        self.special("__ns", node).unwrap_or("/")
    }

    fn special(&self, key: &str, node: &str) -> Option<&str> {
        self.remaps.iter().find(|r| r.from == key && applies(&r.node, node)).map(|r| r.to.as_str())
    }

    /// `name` after the first matching remap rule (exact match of the name as written).
    pub fn remap_name(&self, node: &str, name: &str) -> String {
        self.remaps
            .iter()
            .find(|r| r.from == name && applies(&r.node, node))
            .map_or_else(|| name.to_string(), |r| r.to.clone())
    }

    /// The `-p` overrides for `node`, in order.
    pub fn param_overrides(&self, node: &str) -> Vec<(String, ParameterValue)> {
        self.params.iter().filter(|p| applies(&p.node, node)).map(|p| (p.name.clone(), p.value.clone())).collect()
    }
}

/// Flags of rcl that take no value and change nothing here.
const IGNORED_FLAGS: &[&str] = &[
    "--enable-rosout-logs",
    "--disable-rosout-logs",
    "--enable-stdout-logs",
    "--disable-stdout-logs",
    "--enable-external-lib-logs",
    "--disable-external-lib-logs",
];

/// Splits the arguments (without the program name) into ROS arguments and the rest:
/// `--ros-args` opens a ROS section that `--` or the end closes; inside it
/// `-p/--param [node:]name:=value` (value typed as YAML), `--params-file FILE`,
/// `-r/--remap [node:]from:=to` (including `__ns:=/ns`, `__node:=name`), `--log-level`,
/// `-e/--enclave` and the rcl logging flags. A bare `__ns:=`/`__node:=` (the old syntax) is
/// accepted anywhere.
pub fn parse_ros_args(args: &[String]) -> Result<RosArgs, super::ParamsError> {
    parse_ros_args_text(args).map_err(|reason| super::ParamsError::Args { reason })
}

fn parse_ros_args_text(args: &[String]) -> Result<RosArgs, String> {
    let mut out = RosArgs::default();
    let mut in_section = false;
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        let arg = arg.as_str();
        if arg == "--ros-args" {
            in_section = true;
            continue;
        }
        if arg.starts_with("__ns:=") || arg.starts_with("__node:=") {
            out.remaps.push(parse_remap(arg)?);
            continue;
        }
        if !in_section {
            out.user_args.push(arg.to_string());
            continue;
        }
        let mut value_of = |flag: &str| iter.next().cloned().ok_or_else(|| format!("`{flag}` needs a value"));
        match arg {
            "--" => in_section = false,
            "-p" | "--param" => {
                let text = value_of(arg)?;
                let (node, name, value) = split_assignment(&text).ok_or_else(|| bad_assignment(arg, &text))?;
                let value = parse_param_value(value).map_err(|e| format!("`-p {text}`: parameter `{name}`: {e}"))?;
                out.params.push(ParamOverride { node, name: name.to_string(), value });
            }
            "-r" | "--remap" => out.remaps.push(parse_remap(&value_of(arg)?)?),
            "--params-file" => out.params_files.push(PathBuf::from(value_of(arg)?)),
            "--log-level" => {
                let level = value_of(arg)?;
                let name = level.rsplit_once(":=").map_or(level.as_str(), |(_, l)| l);
                const LEVELS: [&str; 6] = ["debug", "info", "warn", "error", "fatal", "unset"];
                if !LEVELS.contains(&name.to_ascii_lowercase().as_str()) {
                    return Err(format!("`--log-level {level}`: not a level; one of {}", LEVELS.join(", ")));
                }
                out.log_levels.push(level)
            }
            "-e" | "--enclave" => out.enclave = Some(value_of(arg)?),
            flag if IGNORED_FLAGS.contains(&flag) => {}
            other => return Err(format!("unknown ROS argument `{other}` (after --ros-args)")),
        }
    }
    Ok(out)
}

fn bad_assignment(flag: &str, text: &str) -> String {
    format!("`{flag} {text}`: expected [node:]name:=value")
}

/// `[node:]lhs:=rhs` → (node, lhs, rhs).
fn split_assignment(text: &str) -> Option<(Option<String>, &str, &str)> {
    let (lhs, rhs) = text.split_once(":=")?;
    let (node, name) = match lhs.split_once(':') {
        Some((node, name)) => (Some(node.to_string()), name),
        None => (None, lhs),
    };
    (!name.is_empty() && node.as_deref() != Some("")).then_some((node, name, rhs))
}

fn parse_remap(text: &str) -> Result<Remap, String> {
    let (node, from, to) = split_assignment(text).ok_or_else(|| bad_assignment("-r", text))?;
    let valid = match from {
        "__ns" => to.starts_with('/') && (to == "/" || super::is_ros_name(to)),
        "__node" | "__name" => super::is_ros_name(to) && !to.contains('/') && !to.starts_with('~'),
        _ => !to.is_empty(),
    };
    if !valid {
        return Err(format!("`{text}`: `{to}` is not a valid value for `{from}`"));
    }
    let from = if from == "__name" { "__node" } else { from };
    Ok(Remap { node, from: from.to_string(), to: to.to_string() })
}

/// A `-p` value, typed as ROS does it through YAML: `0.3` double, `20` integer, `true`
/// bool, `[1, 2]` array, anything else a string; an empty value is the empty string.
pub fn parse_param_value(text: &str) -> Result<ParameterValue, String> {
    if text.trim().is_empty() {
        return Ok(ParameterValue::String(String::new()));
    }
    match serde_yaml::from_str::<Value>(text) {
        Ok(value) => yaml_to_value(&value),
        // Not YAML (e.g. `a: b: c`): rcl would refuse it too, but a plain string is clearer.
        Err(e) => Err(format!("not a YAML value: {e}")),
    }
}

/// A YAML value as a ROS parameter value. Arrays must be of one type; integers in an array
/// with reals make a double array.
pub fn yaml_to_value(value: &Value) -> Result<ParameterValue, String> {
    match value {
        Value::Bool(b) => Ok(ParameterValue::Boolean(*b)),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => Ok(ParameterValue::Integer(i)),
            (None, Some(d)) if !n.is_u64() => Ok(ParameterValue::Double(d)),
            _ => Err(format!("integer {n} does not fit 64 bits")),
        },
        Value::String(s) => Ok(ParameterValue::String(s.clone())),
        Value::Sequence(items) => sequence_to_value(items),
        Value::Null => Err("has no value (write \"\" for an empty string)".into()),
        Value::Mapping(_) => Err("is a mapping, not a parameter value".into()),
        Value::Tagged(t) => Err(format!("YAML tag {} is not supported", t.tag)),
    }
}

fn sequence_to_value(items: &[Value]) -> Result<ParameterValue, String> {
    let all = |f: fn(&Value) -> bool| items.iter().all(f);
    if items.is_empty() {
        Err("an empty array has no element type".into())
    } else if all(Value::is_bool) {
        Ok(ParameterValue::BooleanArray(items.iter().filter_map(Value::as_bool).collect()))
    } else if all(Value::is_i64) {
        Ok(ParameterValue::IntegerArray(items.iter().filter_map(Value::as_i64).collect()))
    } else if all(|v| v.is_i64() || v.is_f64()) {
        Ok(ParameterValue::DoubleArray(items.iter().filter_map(Value::as_f64).collect()))
    } else if all(Value::is_string) {
        Ok(ParameterValue::StringArray(items.iter().filter_map(|v| v.as_str().map(String::from)).collect()))
    } else {
        Err("array elements must all be bools, integers, reals or strings".into())
    }
}
