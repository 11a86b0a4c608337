//! `touch_locator bag info`: what a bag holds.

use super::read::Bag;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Topics with types and counts, duration, the goal and the result, as text.
pub fn describe(bag: &Bag, size_bytes: usize) -> String {
    let mut s = String::new();
    let mut counts: BTreeMap<u16, usize> = BTreeMap::new();
    for m in &bag.messages {
        *counts.entry(m.channel_id).or_default() += 1;
    }
    let start = bag.messages.iter().map(|m| m.log_ns).min().unwrap_or(0);
    let end = bag.messages.iter().map(|m| m.log_ns).max().unwrap_or(0);
    let _ = writeln!(s, "profile:   {}", bag.profile);
    let _ = writeln!(s, "size:      {:.1} KiB", size_bytes as f64 / 1024.0);
    let _ = writeln!(s, "messages:  {}", bag.messages.len());
    let _ = writeln!(s, "duration:  {:.3} s", (end - start) as f64 * 1e-9);
    if let Some(why) = &bag.truncated {
        let _ = writeln!(s, "TRUNCATED: {why} (the complete part is listed)");
    }
    let _ = writeln!(s, "topics:");
    for (id, ch) in &bag.channels {
        let n = counts.get(id).copied().unwrap_or(0);
        let _ = writeln!(s, "  {:<62} {:>7} msgs  {} ({})", ch.topic, n, ch.type_name, ch.message_encoding);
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
            let fields: Vec<String> = r.iter().map(|(k, v)| format!("{k}={v}")).collect();
            let _ = writeln!(s, "result:    {}", fields.join(", "));
        }
        None => {
            let _ = writeln!(s, "result:    none recorded");
        }
    }
    s
}
