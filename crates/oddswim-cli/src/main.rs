use std::process::ExitCode;

fn main() -> ExitCode {
    let code = oddswim_cli::run_from(std::env::args().collect());
    ExitCode::from(u8::try_from(code).unwrap_or(2))
}
