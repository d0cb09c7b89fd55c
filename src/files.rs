//! The program's files: results read with the batch readers' size limit (a path, or `-` for
//! standard input), and output places checked before any work, so that a run never measures for
//! minutes and then fails to write, nor overwrites what it reads.

use std::io::Read;
use std::path::{Path, PathBuf};

/// The largest result file `cdts view` reads: the limit of the batch requests
/// ([`cdts_api::batch::REQUEST_LIMIT`]).
pub const RESULT_LIMIT: u64 = cdts_api::batch::REQUEST_LIMIT;

/// Where a text comes from: a file, or standard input (`-`, `/dev/stdin`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// Standard input.
    Stdin,
    /// A file.
    File(PathBuf),
}

impl Source {
    /// `-` and `/dev/stdin` are standard input; anything else a file.
    pub fn of(path: &Path) -> Self {
        if path == Path::new("-") || path == Path::new("/dev/stdin") {
            Source::Stdin
        } else {
            Source::File(path.to_path_buf())
        }
    }

    /// How messages name it.
    pub fn name(&self) -> String {
        match self {
            Source::Stdin => "standard input".into(),
            Source::File(p) => p.display().to_string(),
        }
    }
}

/// A reader of `source` (a folder is refused here, not as an empty read).
pub fn open(source: &Source) -> Result<Box<dyn Read>, String> {
    match source {
        Source::Stdin => Ok(Box::new(std::io::stdin().lock())),
        Source::File(p) => {
            let name = p.display();
            let file = std::fs::File::open(p).map_err(|e| format!("cannot read {name}: {e}"))?;
            if file.metadata().is_ok_and(|m| m.is_dir()) {
                return Err(format!("cannot read {name}: it is a directory"));
            }
            Ok(Box::new(file))
        }
    }
}

/// The result file of `cdts view`, read with [`RESULT_LIMIT`]: only its `"view"` is kept (the
/// other fields are skipped as they are read).
pub fn read_result(source: &Source) -> Result<cdts_view::ResultFile, String> {
    cdts_api::batch::read_object(open(source)?, RESULT_LIMIT).map_err(|e| match e {
        cdts_api::batch::BatchError::Json(e) => format!("{}: not a JSON result: {e}", source.name()),
        cdts_api::batch::BatchError::Shape(e) => format!("{}: its \"view\" is malformed: {e}", source.name()),
        other => other.to_string(),
    })
}

/// Whether `a` and `b` name one existing file (through links, `.` and `..`).
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// Checks that a file can be written at `path` without writing it: its folder exists and is a
/// folder, and `path` itself is not a folder.
pub fn check_output_file(path: &Path) -> Result<(), String> {
    let name = path.display();
    if path.is_dir() {
        return Err(format!("cannot write {name}: it is a directory"));
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !parent.is_dir() {
        return Err(format!("cannot write {name}: {} is not a directory", parent.display()));
    }
    Ok(())
}

pub use cdts_api::batch::check_output_dir;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stdin_is_named_by_dash_and_dev_stdin() {
        assert_eq!(Source::of(Path::new("-")), Source::Stdin);
        assert_eq!(Source::of(Path::new("/dev/stdin")), Source::Stdin);
        assert_eq!(Source::of(Path::new("r.json")), Source::File("r.json".into()));
    }

    #[test]
    fn output_places_are_checked() {
        let dir = std::env::temp_dir().join(format!("cdts-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("big.json");
        std::fs::write(&path, "x").unwrap();
        assert!(open(&Source::File(dir.clone())).is_err());
        assert!(check_output_file(&dir).is_err());
        assert!(check_output_file(&path.join("below")).is_err());
        assert!(check_output_dir(&path).is_err(), "a folder through a file");
        assert!(same_file(&path, &dir.join(".").join("big.json")));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
