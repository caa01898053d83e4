//! Running an external renderer: wall time, captured output, and a time limit that kills it.

use std::io::Read;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::thread;
use std::time::{Duration, Instant};

/// What happened to one run of a command.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// The exit status; `None` when the process was killed for exceeding the time limit.
    pub status: Option<ExitStatus>,
    pub timed_out: bool,
    /// Whole-process wall time, from spawn to exit (or to the kill).
    pub wall: Duration,
    pub stdout: String,
    pub stderr: String,
}

impl RunOutcome {
    /// Whether the process exited by itself with status 0.
    pub fn success(&self) -> bool {
        self.status.is_some_and(|s| s.success())
    }

    /// The exit code, if the process exited normally (not by a signal, not killed).
    pub fn code(&self) -> Option<i32> {
        self.status.and_then(|s| s.code())
    }

    /// The signal that ended the process, if any (Unix).
    pub fn signal(&self) -> Option<i32> {
        #[cfg(unix)]
        {
            use std::os::unix::process::ExitStatusExt;
            self.status.and_then(|s| s.signal())
        }
        #[cfg(not(unix))]
        {
            None
        }
    }
}

/// Runs `command` to completion with stdout and stderr captured, killing it (and everything it
/// started) once `timeout` has passed.
///
/// On Unix the command runs in its own process group so that a timeout also ends its children
/// (a shell script's `sleep`, say), which would otherwise keep the output pipes open.
pub fn run_with_timeout(
    command: &mut Command,
    timeout: Option<Duration>,
) -> std::io::Result<RunOutcome> {
    command
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    #[cfg(unix)]
    {
        use std::os::unix::process::CommandExt;
        command.process_group(0);
    }
    let start = Instant::now();
    let mut child = command.spawn()?;
    let stdout = reader(child.stdout.take());
    let stderr = reader(child.stderr.take());
    let mut timed_out = false;
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break Some(status);
        }
        if timeout.is_some_and(|t| start.elapsed() >= t) {
            kill_group(&mut child);
            let _ = child.wait();
            timed_out = true;
            break None;
        }
        thread::sleep(Duration::from_millis(5));
    };
    let wall = start.elapsed();
    Ok(RunOutcome {
        status,
        timed_out,
        wall,
        stdout: stdout.join().unwrap_or_default(),
        stderr: stderr.join().unwrap_or_default(),
    })
}

fn reader<R: Read + Send + 'static>(pipe: Option<R>) -> thread::JoinHandle<String> {
    thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(mut pipe) = pipe {
            let _ = pipe.read_to_end(&mut bytes);
        }
        String::from_utf8_lossy(&bytes).into_owned()
    })
}

/// Kills the child's whole process group (it is its leader), falling back to the child alone.
fn kill_group(child: &mut Child) {
    #[cfg(unix)]
    {
        let group = format!("-{}", child.id());
        let killed = Command::new("kill")
            .args(["-KILL", "--", &group])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if killed {
            return;
        }
    }
    let _ = child.kill();
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn captures_output_and_status() {
        let outcome = run_with_timeout(
            Command::new("sh").args(["-c", "echo out; echo err >&2; exit 3"]),
            None,
        )
        .unwrap();
        assert_eq!(outcome.stdout, "out\n");
        assert_eq!(outcome.stderr, "err\n");
        assert_eq!(outcome.code(), Some(3));
        assert!(!outcome.timed_out && !outcome.success());
    }

    #[test]
    fn kills_a_slow_command_and_its_children() {
        let start = Instant::now();
        let outcome = run_with_timeout(
            Command::new("sh").args(["-c", "echo started; sleep 30; echo never"]),
            Some(Duration::from_millis(300)),
        )
        .unwrap();
        assert!(outcome.timed_out);
        assert!(outcome.status.is_none());
        assert_eq!(outcome.stdout, "started\n");
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "took {:?}",
            start.elapsed()
        );
        assert!(outcome.wall >= Duration::from_millis(300));
    }

    #[test]
    fn reports_signals() {
        let outcome =
            run_with_timeout(Command::new("sh").args(["-c", "kill -SEGV $$"]), None).unwrap();
        assert_eq!(outcome.signal(), Some(11));
        assert_eq!(outcome.code(), None);
    }

    #[test]
    fn measures_wall_time() {
        let outcome = run_with_timeout(
            Command::new("sh").args(["-c", "sleep 0.2"]),
            Some(Duration::from_secs(20)),
        )
        .unwrap();
        assert!(outcome.success());
        assert!(outcome.wall >= Duration::from_millis(200));
    }
}
