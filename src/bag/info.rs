//! `touch_locator bag info`: what a bag holds.

use super::read::Bag;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Topics with types and counts (and messages that do not decode as their channel's
/// type), duration, the goal, the messages the recorder dropped and the result, as text.
pub fn describe(bag: &Bag, size_bytes: usize) -> String {
    let mut s = String::new();
    let roles = bag.roles().unwrap_or_default();
    let mut counts: BTreeMap<u16, (usize, usize)> = BTreeMap::new();
    for m in &bag.messages {
        let c = counts.entry(m.channel_id).or_default();
        c.0 += 1;
        if roles.get(&m.channel_id).is_some_and(|&role| !super::replay::decodes(role, &m.data)) {
            c.1 += 1;
        }
    }
    let undecodable: usize = counts.values().map(|c| c.1).sum();
    let start = bag.messages.iter().map(|m| m.log_ns).min().unwrap_or(0);
    let end = bag.messages.iter().map(|m| m.log_ns).max().unwrap_or(0);
    let _ = writeln!(s, "profile:   {}", bag.profile);
    let _ = writeln!(s, "size:      {:.1} KiB", size_bytes as f64 / 1024.0);
    let _ = writeln!(s, "messages:  {} ({undecodable} undecodable)", bag.messages.len());
    let _ = writeln!(s, "duration:  {:.3} s", (end - start) as f64 * 1e-9);
    if let Some(why) = &bag.truncated {
        let _ = writeln!(s, "TRUNCATED: {why} (the complete part is listed)");
    }
    let _ = writeln!(s, "topics:");
    for (id, ch) in &bag.channels {
        let (n, bad) = counts.get(id).copied().unwrap_or((0, 0));
        let bad = if bad > 0 { format!(", {bad} UNDECODABLE") } else { String::new() };
        let _ = writeln!(s, "  {:<62} {:>7} msgs  {} ({}){bad}", ch.topic, n, ch.type_name, ch.message_encoding);
    }
    if let Some(m) = bag.metadata("touch_locator") {
        for key in ["goal_id", "goal", "seed", "map_path"] {
            if let Some(v) = m.get(key) {
                let _ = writeln!(s, "{key:<10} {v}");
            }
        }
    }
    match bag.metadata("touch_locator_result") {
        Some(r) => {
            let dropped = r.get("dropped_messages").map_or("not recorded", String::as_str);
            let _ = writeln!(s, "dropped:   {dropped} (messages the recorder could not keep up with)");
            let fields: Vec<String> = r.iter().map(|(k, v)| format!("{k}={v}")).collect();
            let _ = writeln!(s, "result:    {}", fields.join(", "));
        }
        None => {
            let _ = writeln!(s, "result:    none recorded");
        }
    }
    s
}
