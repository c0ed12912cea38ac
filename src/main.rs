//! `hydro`: the command line. Each subcommand lives in `src/cmd/`.

mod cmd;

fn main() -> std::process::ExitCode {
    cmd::run()
}
