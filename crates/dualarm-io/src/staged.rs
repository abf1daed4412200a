//! Folders that never mix two runs: a run (or a comparison) is built in a
//! visibly incomplete sibling, `.NAME.partial-PID`, and renamed into place
//! when it is whole. A folder already in use is refused unless told to
//! replace it, and then it is replaced whole: on Linux the two folders are
//! swapped in one step (`renameat2(RENAME_EXCHANGE)`), so a kill at any
//! moment leaves the old run or the new one under NAME, and at most a
//! `.NAME.partial-PID` beside it (removed by the next run into NAME).

use std::path::{Path, PathBuf};

use crate::folder::{ensure_dir, OutputError};

/// A folder being built: write into [`Staged::path`], then [`Staged::commit`].
/// Dropped without a commit (an error on the way), the partial folder is removed.
#[derive(Debug)]
pub struct Staged {
    target: PathBuf,
    partial: PathBuf,
    replace: bool,
    committed: bool,
}

fn other(path: &Path, message: String) -> OutputError {
    OutputError { path: path.to_path_buf(), source: std::io::Error::other(message) }
}

/// True when `dir` exists and holds anything (or is not a folder).
pub fn in_use(dir: &Path) -> bool {
    match std::fs::read_dir(dir) {
        Ok(mut entries) => entries.next().is_some(),
        Err(e) => e.kind() != std::io::ErrorKind::NotFound,
    }
}

/// Whether process `pid` is alive (Linux: `/proc/PID`; elsewhere assumed alive).
pub fn pid_alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        true
    }
}

impl Staged {
    /// Starts building `target`. Refused when `target` is in use (holds files)
    /// unless `replace`; partial folders of `target` left by killed processes are removed.
    pub fn create(target: &Path, replace: bool) -> Result<Self, OutputError> {
        let name = target.file_name().and_then(|n| n.to_str()).ok_or_else(|| other(target, "expected a folder name (UTF-8) at the end of the path".into()))?;
        if let Some(file) = target.ancestors().skip(1).find(|a| !a.as_os_str().is_empty() && a.exists() && !a.is_dir()) {
            return Err(other(target, format!("lies under {}, which is a file, not a folder", file.display())));
        }
        if target.exists() && !target.is_dir() {
            return Err(other(target, "exists and is not a folder".into()));
        }
        if replace && in_use(target) {
            refuse_working_folder(target)?;
        }
        if in_use(target) && !replace {
            return Err(other(
                target,
                "is in use (it holds files, e.g. an earlier run): refusing to mix two runs in one folder; replace it whole with --force, or choose another folder".into(),
            ));
        }
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        ensure_dir(&parent)?;
        remove_stale_partials(&parent);
        let partial = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if partial.exists() {
            std::fs::remove_dir_all(&partial).map_err(|source| OutputError { path: partial.clone(), source })?;
        }
        std::fs::create_dir(&partial).map_err(|source| OutputError { path: partial.clone(), source })?;
        Ok(Self { target: target.to_path_buf(), partial, replace, committed: false })
    }

    /// Where to write the files now.
    pub fn path(&self) -> &Path {
        &self.partial
    }

    /// Where the folder will be.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Puts the whole folder in place; returns its final path.
    pub fn commit(mut self) -> Result<PathBuf, OutputError> {
        let at = |source| OutputError { path: self.target.clone(), source };
        if !in_use(&self.target) {
            // absent or an empty folder: rename(2) replaces an empty folder in one step
            std::fs::rename(&self.partial, &self.target).map_err(at)?;
        } else if !self.replace {
            return Err(other(&self.target, "was filled by someone else while this run was made; the run is left in the partial folder beside it".into()));
        } else {
            exchange(&self.partial, &self.target).map_err(at)?;
            // the old run now sits at the partial name: visibly incomplete, then gone
            std::fs::remove_dir_all(&self.partial).map_err(|source| OutputError { path: self.partial.clone(), source })?;
        }
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.partial);
        }
    }
}

/// The process id of a partial folder's name, `.NAME.partial-PID`.
fn partial_pid(file: &str) -> Option<u32> {
    let rest = file.strip_prefix('.')?;
    let (_, pid) = rest.rsplit_once(".partial-")?;
    pid.parse().ok()
}

/// Removes the `.NAME.partial-PID` folders in `parent`, whatever their NAME,
/// whose process is gone (a run or comparison killed while it was built).
fn remove_stale_partials(parent: &Path) {
    let Ok(entries) = std::fs::read_dir(parent) else { return };
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(pid) = file.to_str().and_then(partial_pid) else { continue };
        if pid != std::process::id() && !pid_alive(pid) && e.file_type().is_ok_and(|t| t.is_dir()) {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// Refuses to replace the working folder or a folder above it: replacing it
/// would pull the ground from under the command and whatever else runs there.
fn refuse_working_folder(target: &Path) -> Result<(), OutputError> {
    let (Ok(t), Ok(cwd)) = (std::fs::canonicalize(target), std::env::current_dir().and_then(std::fs::canonicalize)) else { return Ok(()) };
    if cwd.starts_with(&t) {
        return Err(other(target, format!("is the working folder or holds it ({}): a run never replaces it; choose another folder", cwd.display())));
    }
    Ok(())
}

/// Swaps two folders in one step (Linux), or, elsewhere, moves the old one
/// aside, the new one in, and the old one to `a` (two renames).
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let ca = CString::new(a.as_os_str().as_bytes())?;
    let cb = CString::new(b.as_os_str().as_bytes())?;
    // SAFETY: two NUL-terminated paths that outlive the call; renameat2 reads them only.
    let r = unsafe { libc::syscall(libc::SYS_renameat2, libc::AT_FDCWD, ca.as_ptr(), libc::AT_FDCWD, cb.as_ptr(), libc::RENAME_EXCHANGE) };
    if r == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    let aside = a.with_extension("old");
    std::fs::rename(b, &aside)?;
    std::fs::rename(a, b)?;
    std::fs::rename(&aside, a)
}

/// A lock on a folder (`DIR/.lock`) so that two processes never work in one
/// folder at once: an exclusive `flock` on the file, held for the lock's
/// life, which the kernel releases when the process ends however it ends, so
/// a lock is never stale and a live process that merely reuses an old lock's
/// pid is no owner. The file holds the owner's process id, for messages; it
/// is removed when the lock is dropped.
#[derive(Debug)]
pub struct Lock {
    path: PathBuf,
    #[allow(dead_code)] // holds the flock for the lock's life
    file: std::fs::File,
}

impl Lock {
    /// Takes the lock on `dir` (a folder that exists); refused, naming the
    /// owner's process id, while another process holds it.
    pub fn acquire(dir: &Path) -> Result<Self, OutputError> {
        use std::io::{Seek, Write};
        let path = dir.join(".lock");
        let at = |source| OutputError { path: path.clone(), source };
        for _ in 0..8 {
            let mut file = std::fs::OpenOptions::new().read(true).write(true).create(true).truncate(false).open(&path).map_err(at)?;
            if !try_lock(&file).map_err(at)? {
                let owner = std::fs::read_to_string(&path).ok().and_then(|t| t.trim().parse::<u32>().ok());
                let who = owner.map_or_else(|| "another process".to_string(), |pid| format!("process {pid}"));
                return Err(other(dir, format!("is in use by {who} (it holds the lock {}); wait for it to end", path.display())));
            }
            // the file locked must still be the one at `path` (a holder may have just removed it)
            if !same_file(&file, &path) {
                continue;
            }
            file.set_len(0).map_err(at)?;
            file.rewind().map_err(at)?;
            writeln!(file, "{}", std::process::id()).map_err(at)?;
            return Ok(Self { path, file });
        }
        Err(other(dir, format!("cannot take the lock {}: it keeps being replaced", path.display())))
    }
}

impl Drop for Lock {
    fn drop(&mut self) {
        // removed while still held, so no other process can lock this file and find it gone
        let _ = std::fs::remove_file(&self.path);
    }
}

/// `flock(LOCK_EX | LOCK_NB)`: true when taken, false when another process holds it.
#[cfg(unix)]
fn try_lock(file: &std::fs::File) -> std::io::Result<bool> {
    use std::os::fd::AsRawFd;
    // SAFETY: flock on a file descriptor this File owns, for the File's life.
    let r = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) };
    if r == 0 {
        return Ok(true);
    }
    let e = std::io::Error::last_os_error();
    if e.raw_os_error() == Some(libc::EWOULDBLOCK) {
        Ok(false)
    } else {
        Err(e)
    }
}

#[cfg(not(unix))]
fn try_lock(_file: &std::fs::File) -> std::io::Result<bool> {
    Ok(true)
}

/// Whether the open `file` is the file now at `path` (same device and inode).
#[cfg(unix)]
fn same_file(file: &std::fs::File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &std::fs::File, path: &Path) -> bool {
    path.exists()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("dualarm-io-staged-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_used_folder_is_refused_unless_replaced_and_then_replaced_whole() {
        let root = scratch("replace");
        let target = root.join("run");
        std::fs::create_dir(&target).unwrap();
        std::fs::write(target.join("old.txt"), "old").unwrap();
        assert!(Staged::create(&target, false).unwrap_err().to_string().contains("--force"));
        let s = Staged::create(&target, true).unwrap();
        assert!(s.path().file_name().unwrap().to_str().unwrap().starts_with(".run.partial-"));
        std::fs::write(s.path().join("new.txt"), "new").unwrap();
        assert!(target.join("old.txt").exists(), "the old run stays whole until the commit");
        s.commit().unwrap();
        let names: Vec<_> = std::fs::read_dir(&root).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, vec![std::ffi::OsString::from("run")], "no partial sibling left");
        assert!(target.join("new.txt").exists() && !target.join("old.txt").exists());
    }

    #[test]
    fn an_uncommitted_folder_leaves_nothing_and_an_empty_target_is_filled() {
        let root = scratch("drop");
        let target = root.join("run");
        drop(Staged::create(&target, false).unwrap());
        assert_eq!(std::fs::read_dir(&root).unwrap().count(), 0);
        std::fs::create_dir(&target).unwrap();
        let s = Staged::create(&target, false).unwrap();
        std::fs::write(s.path().join("a"), "x").unwrap();
        s.commit().unwrap();
        assert!(target.join("a").exists());
    }

    #[test]
    fn a_lock_is_exclusive_while_its_process_lives() {
        let root = scratch("lock");
        let lock = Lock::acquire(&root).unwrap();
        assert_eq!(std::fs::read_to_string(root.join(".lock")).unwrap(), format!("{}\n", std::process::id()), "the owner's pid, written under the lock");
        assert!(Lock::acquire(&root).unwrap_err().to_string().contains(&std::process::id().to_string()));
        drop(lock);
        assert!(!root.join(".lock").exists());
        // a lock file left by a process that is gone (or naming a live one that holds no lock) is taken
        std::fs::write(root.join(".lock"), "1\n").unwrap();
        let _again = Lock::acquire(&root).unwrap();
    }
}
