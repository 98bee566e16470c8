//! Native command line: `lunette info|spectrum|segment|…`, see `lunette --help`.

use lunette::cli::{run, Io};
use std::io::Write;

/// Files, the standard streams, and a progress bar on stderr when it is a terminal.
struct NativeIo {
    bar: progress::Bar,
}

impl Io for NativeIo {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        std::fs::read(path).map_err(|e| format!("{path}: {e}"))
    }
    fn write(&mut self, path: &str, bytes: &[u8]) -> Result<(), String> {
        if let Some(dir) = std::path::Path::new(path).parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(path, bytes).map_err(|e| format!("{path}: {e}"))
    }
    fn list_dir(&mut self, path: &str) -> Result<Vec<String>, String> {
        let entries = std::fs::read_dir(path).map_err(|e| format!("{path}: {e}"))?;
        let mut names: Vec<String> = entries.filter_map(|e| e.ok()?.file_name().into_string().ok()).collect();
        names.sort();
        Ok(names)
    }
    fn stdout(&mut self, text: &str) {
        let _ = std::io::stdout().write_all(text.as_bytes());
    }
    fn stderr(&mut self, text: &str) {
        self.bar.suspend(|| std::io::stderr().write_all(text.as_bytes()).unwrap_or(()));
    }
    fn progress(&mut self, done: usize, total: usize, name: &str) {
        self.bar.show(done, total, name);
    }
}

/// The progress bar (indicatif), on a terminal only; none where the binary is built for wasm
/// (`cargo test --target wasm32-unknown-unknown` builds it too).
#[cfg(not(target_arch = "wasm32"))]
mod progress {
    use indicatif::{ProgressBar, ProgressStyle};
    use std::io::IsTerminal;

    #[derive(Default)]
    pub struct Bar(Option<ProgressBar>);

    impl Bar {
        /// Runs `write` with the bar out of the way.
        pub fn suspend(&self, write: impl FnOnce()) {
            match &self.0 {
                Some(bar) => bar.suspend(write),
                None => write(),
            }
        }

        /// `done` of `total`, the next being `name`; the bar goes when all are done.
        pub fn show(&mut self, done: usize, total: usize, name: &str) {
            if total < 2 || !std::io::stderr().is_terminal() {
                return;
            }
            let bar = self.0.get_or_insert_with(|| {
                let bar = ProgressBar::new(total as u64);
                bar.set_style(ProgressStyle::with_template("{bar:30} {pos}/{len} {elapsed} {msg}").unwrap_or_else(|_| ProgressStyle::default_bar()));
                bar
            });
            bar.set_position(done as u64);
            bar.set_message(name.to_string());
            if done == total {
                bar.finish_and_clear();
            }
        }
    }
}

#[cfg(target_arch = "wasm32")]
mod progress {
    #[derive(Default)]
    pub struct Bar;

    impl Bar {
        pub fn suspend(&self, write: impl FnOnce()) {
            write();
        }
        pub fn show(&mut self, _done: usize, _total: usize, _name: &str) {}
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(run(&args, &mut NativeIo { bar: progress::Bar::default() }));
}
