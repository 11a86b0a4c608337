//! Where the bundled files (`config/…`, `maps/…`) are: beside the working directory, in a
//! colcon install space's share folder, or in the source tree.

use std::path::PathBuf;

/// A bundled file (`config/…`, `maps/…`): as given when it exists; else in the install
/// space's share folder, `<prefix>/share/touch_locator/` for a binary installed by colcon
/// at `<prefix>/lib/touch_locator/touch_locator`; else in the crate's own folder (so the
/// binary of a source checkout works from any directory). The path as given when none has it.
pub fn find_resource(path: &std::path::Path) -> PathBuf {
    let exe = std::env::current_exe().ok();
    resource_in(path, exe.as_deref(), std::path::Path::new(env!("CARGO_MANIFEST_DIR")))
}

/// [`find_resource`] with the executable and the source tree given.
pub fn resource_in(path: &std::path::Path, exe: Option<&std::path::Path>, source: &std::path::Path) -> PathBuf {
    if path.exists() || path.is_absolute() {
        return path.to_path_buf();
    }
    let share =
        exe.and_then(|exe| exe.parent()?.parent()?.parent().map(|prefix| prefix.join("share").join("touch_locator")));
    share
        .into_iter()
        .chain([source.to_path_buf()])
        .map(|root| root.join(path))
        .find(|candidate| candidate.exists())
        .unwrap_or_else(|| path.to_path_buf())
}

#[cfg(test)]
mod tests {
    use super::resource_in;
    use std::path::Path;

    /// Install space first (colcon's layout), then the source tree, else the path as given.
    #[test]
    fn a_bundled_file_resolves_from_the_install_share_then_the_source_tree() {
        let dir = std::env::temp_dir().join(format!("touch_locator_resource_{}", std::process::id()));
        let prefix = dir.join("install");
        let share = prefix.join("share/touch_locator/maps");
        let source = dir.join("src");
        std::fs::create_dir_all(&share).unwrap();
        std::fs::create_dir_all(source.join("maps")).unwrap();
        std::fs::write(share.join("a.yaml"), "").unwrap();
        std::fs::write(source.join("maps/a.yaml"), "").unwrap();
        std::fs::write(source.join("maps/b.yaml"), "").unwrap();
        let exe = prefix.join("lib/touch_locator/touch_locator");
        let find = |p: &str| resource_in(Path::new(p), Some(&exe), &source);
        assert_eq!(find("maps/a.yaml"), prefix.join("share/touch_locator/maps/a.yaml"));
        assert_eq!(find("maps/b.yaml"), source.join("maps/b.yaml"));
        assert_eq!(find("maps/c.yaml"), Path::new("maps/c.yaml"));
        assert_eq!(resource_in(Path::new("maps/a.yaml"), None, &source), source.join("maps/a.yaml"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
