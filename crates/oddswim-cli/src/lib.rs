//! `oddswim`: the command-line front of oddswim-core. It parses, calls and writes; no mathematics.
//! The same entry point serves the `oddswim` binary and, through the Python extension, the
//! `oddswim` command that `pip install` puts on the PATH.

pub mod certificate;
mod output;
pub mod proof;

use clap::{Args, Parser, Subcommand};
use num_rational::BigRational;
use oddswim_core::gait::Gait;
use oddswim_core::ode::Integrator;
use oddswim_core::Swimmer;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

#[derive(Parser)]
#[command(
    name = "oddswim",
    version,
    about = "Geometric control of the odd-elastic Purcell swimmer",
    after_help = "The optimiser, `oddswim optimise`, drives scipy, the curvature maps, `oddswim \
                  curvature`, numpy's FFT, the Cartan group's cut and conjugate times, `oddswim \
                  cartan`, scipy's elliptic functions, and the steering synthesis over targets, \
                  `oddswim synthesis`, scipy's optimiser: they come with the Python package (the \
                  oddswim command that pip installs, or python -m oddswim optimise / curvature / \
                  cartan / synthesis)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Args, Clone, Copy)]
struct ModelArgs {
    /// Drag ratio eta/xi (> 0).
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    nu: f64,
    /// Joint stiffness (> 0).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    k: f64,
    /// Odd modulus.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    ko: f64,
}

impl ModelArgs {
    fn swimmer(&self) -> Result<Swimmer, String> {
        Swimmer::new(self.nu, self.k, self.ko).map_err(|e| e.to_string())
    }
}

/// Exact parameters: integers, fractions (3/5) or terminating decimals (1.1, read as 11/10).
#[derive(Args, Clone)]
struct ExactArgs {
    /// Drag ratio eta/xi (> 0), exactly.
    #[arg(long, default_value = "2")]
    nu: String,
    /// Joint stiffness (> 0), exactly.
    #[arg(long, default_value = "1")]
    k: String,
    /// Odd modulus, exactly.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    ko: String,
}

impl ExactArgs {
    fn exact(self) -> certificate::Exact {
        certificate::Exact {
            nu: self.nu,
            k: self.k,
            ko: self.ko,
        }
    }
}

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum GaitKind {
    /// eps sin(omega t) (d_-1, d_+1), Table 1's "single reciprocal input" with d = (1, -1).
    Reciprocal,
    /// eps (sin omega t, cos omega t), Table 1's "two phase-shifted inputs".
    PhaseShifted,
    /// A Fourier series given by --coeffs.
    Fourier,
}

#[derive(Subcommand)]
enum Command {
    /// det L over the shape torus [-pi, pi)^2 on an N x N grid.
    #[command(
        after_help = "Example:\n  oddswim detl --nu 2 --k 1 --ko 0.6 --grid 512 --out detl.npy"
    )]
    Detl {
        #[command(flatten)]
        model: ModelArgs,
        /// Points per axis.
        #[arg(long, default_value_t = 256)]
        grid: usize,
        /// Output file: .npy (float64, shape (N, N), rows alpha_p1) or .csv (alpha_m1,alpha_p1,det_l).
        #[arg(long)]
        out: PathBuf,
    },
    /// Trace Sigma = {det L = 0} on the torus, with the bracket-generation certificate at every point.
    #[command(
        after_help = "Example:\n  oddswim sigma --nu 2 --ko 0.6 --grid 512 --format json --out sigma.json"
    )]
    Sigma {
        #[command(flatten)]
        model: ModelArgs,
        /// Resolution of the seeding det L grid (points per axis).
        #[arg(long, default_value_t = 256)]
        grid: usize,
        /// Output format.
        #[arg(long, value_enum, default_value_t = output::Format::Csv)]
        format: output::Format,
        /// Write here instead of standard output.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// The exact det L at the straight shape for rational parameters, e.g. --ko 3/5.
    #[command(after_help = "Example:\n  oddswim exact --nu 2 --k 1 --ko 3/5")]
    Exact {
        #[command(flatten)]
        model: ExactArgs,
    },
    /// Prove that the bracket family up to degree 4 has rank 5 on the whole shape torus, by
    /// interval enclosures on adaptive boxes; or re-check a certificate file with --check, or
    /// a folder of range files and the theorem they prove together with --check-all.
    #[command(
        after_help = "By the K-scaling lemma the result holds for every k and ko at this nu.\n\n\
                      Examples:\n  oddswim certify --nu 2 --k 1 --out cert.json\n  \
                      oddswim certify --check cert.json\n  \
                      oddswim certify --check-all python/oddswim/certificates --sample 0.01\n\n\
                      Exit status: 0 when the torus is certified (or the files re-verify), \
                      1 when it is not, 2 for bad input.",
        group(clap::ArgGroup::new("checking").args(["check", "check_all"]))
    )]
    Certify {
        #[command(flatten)]
        model: ExactArgs,
        /// The uniform grid the search starts from: 4^LEVEL boxes.
        #[arg(long, default_value_t = 6)]
        start_level: u8,
        /// Boxes undecided at this level (side 2 pi / 2^LEVEL) stay undecided.
        #[arg(long, default_value_t = 12)]
        max_level: u8,
        /// Degree-4 minors tried on a box that det L does not decide.
        #[arg(long, default_value_t = 3)]
        minors: usize,
        /// Write the certificate here (JSON).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Certify every nu in [--nu, --nu-max] (exactly), in slabs of nu.
        #[arg(long, conflicts_with = "checking")]
        nu_max: Option<String>,
        /// Over a range: how often a failing slab of nu is halved.
        #[arg(long, default_value_t = 4)]
        halvings: u8,
        /// Re-verify this certificate file (one nu or a range) instead of searching.
        #[arg(long, conflicts_with = "out")]
        check: Option<PathBuf>,
        /// Re-verify every certificate file of this folder (*.json, *.json.xz, each a range of
        /// nu) and state what they prove together: the theorem on the union of their ranges,
        /// with the step on each part, and what of nu > 1 they leave out.
        #[arg(long, conflicts_with = "out")]
        check_all: Option<PathBuf>,
        /// With --check or --check-all: "reference" re-encloses with interval coefficients (the proof);
        /// "fast" uses the search's float coefficients with their rounding bound, several times
        /// faster, and then that bound is trusted too.
        #[arg(long, default_value = "reference", requires = "checking")]
        arithmetic: String,
        /// With --check or --check-all: re-enclose only this random fraction of the claims, in (0, 1] (the
        /// tiling and the covering are checked in full). A sample that finds no fault is not
        /// the proof: the check without --sample is.
        #[arg(long, requires = "checking")]
        sample: Option<f64>,
        /// With --sample: the seed that picks the claims (the same on any machine).
        #[arg(long, default_value_t = 0, requires = "sample")]
        seed: u64,
        /// "none" covers the whole torus with boxes; "reflection" covers alpha_-1 >= 0 and
        /// "reflection-and-swap" a quarter, the exact symmetries of the rank covering the rest
        /// (about 2 and 4 times faster). A check reads the symmetry from the file.
        #[arg(long, default_value = "none", conflicts_with = "checking")]
        symmetry: String,
        /// The coordinates of the fields: "body" (Appendix A's), or "centroid-scaled", the
        /// links' centroid divided by nu - 1, whose minors are the body frame's over
        /// (nu - 1)^2 and have a limit at nu = 1: the frame that certifies ranges from nu = 1
        /// (the claim then holds on the range without nu = 1). A check reads it from the file.
        #[arg(long, default_value = "body", conflicts_with = "checking")]
        frame: String,
        /// The highest bracket degree whose minors may decide a box: 4, or 5 where the
        /// degree-4 family loses rank (near nu = 1.19845, where Sigma meets the shapes fixed
        /// by alpha -> -alpha). The certificate then proves step <= 5.
        #[arg(long, default_value_t = 4, conflicts_with = "checking")]
        degree: u8,
        /// Stop, not certified, after evaluating this many boxes (per slab over a range).
        #[arg(long, conflicts_with = "checking")]
        max_boxes: Option<usize>,
        /// Search to the depth limit even after a whole level of boxes has decided nothing
        /// (by default the search stops there: near nu = 1 it would split every box).
        #[arg(long, conflicts_with = "checking")]
        exhaustive: bool,
        /// Over a range: run the slabs as tasks on a dask LocalCluster of this many worker
        /// processes (default: one per core; 0: in this process, without dask).
        #[arg(long, requires = "nu_max")]
        workers: Option<usize>,
        /// Over a range: run the slabs on the running dask cluster at this address.
        #[arg(long, requires = "nu_max", conflicts_with = "workers")]
        scheduler: Option<String>,
        /// Over a range: go on from --out, the file a stopped run of the same range left.
        #[arg(long, requires = "nu_max", requires = "out")]
        resume: bool,
    },
    /// The steady periodic orbit of one gait and its per-cycle statistics, as JSON.
    #[command(
        after_help = "Examples:\n  oddswim cycle --ko 0.6 --gait reciprocal --eps 0.3 --omega 4\n  \
                            oddswim cycle --ko 0.6 --gait fourier --omega 4 --coeffs 0,0.3,0,-0.3,0.1,0,0,0.1 --out c.json"
    )]
    Cycle {
        #[command(flatten)]
        model: ModelArgs,
        /// The gait's form.
        #[arg(long, value_enum, default_value_t = GaitKind::Reciprocal)]
        gait: GaitKind,
        /// Amplitude (reciprocal and phase-shifted gaits).
        #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
        eps: f64,
        /// Angular frequency (> 0).
        #[arg(long, default_value_t = 4.0, allow_negative_numbers = true)]
        omega: f64,
        /// Direction (d_-1, d_+1) of the reciprocal gait.
        #[arg(long, value_delimiter = ',', default_values_t = [1.0, -1.0], allow_negative_numbers = true)]
        direction: Vec<f64>,
        /// Fourier coefficients, 4 per harmonic: (cos, sin) for alpha_-1, then for alpha_+1.
        #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
        coeffs: Vec<f64>,
        /// spectral: Fourier collocation of the periodic orbit (the fastest); dopri:
        /// Dormand-Prince 5(4) at rtol 1e-12; rk4: RK4 with --steps per period.
        #[arg(long, default_value = "spectral")]
        method: String,
        #[arg(long, default_value_t = 2000)]
        steps: usize,
        /// Write here instead of standard output.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

fn torus_axis(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| -PI + 2.0 * PI * i as f64 / n as f64)
        .collect()
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Detl { model, grid, out } => {
            if !(2..=8192).contains(&grid) {
                return Err(format!("--grid must be between 2 and 8192, got {grid}"));
            }
            let s = model.swimmer()?;
            let axis = torus_axis(grid);
            let bar = output::Progress::new("det L rows");
            let values = output::grid_rows(&s, &axis, &|d| bar.update(d, grid))?;
            bar.finish();
            output::write_grid(&out, &axis, &values)?;
            eprintln!("wrote {} ({grid} x {grid})", out.display());
            Ok(())
        }
        Command::Sigma {
            model,
            grid,
            format,
            out,
        } => {
            if !(8..=8192).contains(&grid) {
                return Err(format!("--grid must be between 8 and 8192, got {grid}"));
            }
            let s = model.swimmer()?;
            let bar = output::Progress::new("tracing Sigma");
            let t = oddswim_core::sigma::trace(&s.params, grid, &|d, n| bar.update(d, n))
                .map_err(|e| e.to_string())?;
            bar.finish();
            let text = match format {
                output::Format::Csv => output::sigma_csv(&t),
                output::Format::Json => output::sigma_json(&t, &model.nu, &model.k, &model.ko),
            };
            let summary = output::sigma_summary(&t);
            match out {
                Some(path) => {
                    std::fs::write(&path, text)
                        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                    output::emit(&format!("{summary}\n"))?;
                }
                None => {
                    output::emit(&text)?;
                    eprintln!("{summary}");
                }
            }
            Ok(())
        }
        Command::Cycle {
            model,
            gait,
            eps,
            omega,
            direction,
            coeffs,
            method,
            steps,
            out,
        } => {
            let s = model.swimmer()?;
            let err = |e: oddswim_core::Error| e.to_string();
            let g = match gait {
                GaitKind::Reciprocal => {
                    let [a, b] = direction[..] else {
                        return Err(format!(
                            "--direction needs two numbers, got {}",
                            direction.len()
                        ));
                    };
                    Gait::reciprocal(eps, omega, [a, b]).map_err(err)?
                }
                GaitKind::PhaseShifted => Gait::phase_shifted(eps, omega).map_err(err)?,
                GaitKind::Fourier => {
                    if coeffs.is_empty() || !coeffs.len().is_multiple_of(4) {
                        return Err(format!(
                            "--coeffs needs 4 numbers per harmonic, got {}",
                            coeffs.len()
                        ));
                    }
                    Gait::from_coefficients(omega, [0.0; 2], &coeffs).map_err(err)?
                }
            };
            let m = match method.as_str() {
                "spectral" => None,
                "dopri" => Some(Integrator::Dopri {
                    rtol: 1e-12,
                    atol: 1e-14,
                }),
                "rk4" => Some(Integrator::Rk4 { steps }),
                other => {
                    return Err(format!(
                        "--method must be spectral, dopri or rk4, got {other:?}"
                    ))
                }
            };
            let c = match m {
                None => oddswim_core::periodic::steady_cycle(&s.params, &g),
                Some(m) => oddswim_core::simulate::steady_cycle(&s.params, &g, m),
            }
            .map_err(err)?;
            let text = output::cycle_json(&c, &model.nu, &model.k, &model.ko);
            match out {
                Some(path) => std::fs::write(&path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?,
                None => output::emit(&text)?,
            }
            Ok(())
        }
        Command::Certify {
            model,
            start_level,
            max_level,
            minors,
            out,
            nu_max,
            halvings,
            check,
            check_all,
            arithmetic,
            sample,
            seed,
            symmetry,
            frame,
            degree,
            max_boxes,
            exhaustive,
            workers,
            scheduler,
            resume,
        } => {
            if workers.is_some() || scheduler.is_some() || resume {
                // Only this binary gets here: pip's `oddswim` runs range searches in Python.
                return Err("--workers, --scheduler and --resume run a range on \
                            dask.distributed, through the `oddswim` command that pip installs \
                            with the Python package; this binary searches the slabs itself"
                    .into());
            }
            let options = oddswim_core::certify::Options {
                start_level,
                max_level,
                minors,
                symmetry: oddswim_core::certify::Symmetry::named(&symmetry)
                    .map_err(|e| e.to_string())?,
                degree,
                max_boxes,
                stop_when_a_level_decides_nothing: !exhaustive,
                frame: oddswim_core::centroid::Frame::named(&frame).map_err(|e| e.to_string())?,
            };
            options.validate().map_err(|e| e.to_string())?;
            let sample = || {
                sample
                    .map(|f| certificate::Sample::new(f, seed))
                    .transpose()
            };
            if let Some(dir) = check_all {
                return check_folder(&dir, arithmetic_named(&arithmetic)?, sample()?);
            }
            match (check, nu_max) {
                (Some(path), _) => {
                    check_certificate(&path, arithmetic_named(&arithmetic)?, sample()?)
                }
                (None, Some(nu_max)) => {
                    search_range(&model.exact(), &nu_max, options, halvings, out.as_deref())
                }
                (None, None) => search_certificate(&model.exact(), &options, out.as_deref()),
            }
        }
        Command::Exact { model } => {
            let p = model.exact().params()?;
            let d = oddswim_core::detl::det_l_straight_exact(&p).map_err(|e| e.to_string())?;
            output::emit(&format!("{d}\n"))?;
            Ok(())
        }
    }
}

/// The outcome "not certified": reported, with exit status 1, but not an error of the input.
pub const NOT_CERTIFIED: &str = "not certified";

fn outcome(certified: bool) -> Result<(), String> {
    if certified {
        Ok(())
    } else {
        Err(NOT_CERTIFIED.into())
    }
}

fn search_certificate(
    exact: &certificate::Exact,
    options: &oddswim_core::certify::Options,
    out: Option<&std::path::Path>,
) -> Result<(), String> {
    let p = oddswim_core::certify::enclose(&exact.params()?);
    let bar = output::Progress::new("certifying (per mille of the torus settled)");
    let start = std::time::Instant::now();
    let cert = oddswim_core::certify::certify(&p, options, &|g| {
        bar.update((g.settled * 1000.0).round() as usize, 1000)
    })
    .map_err(|e| e.to_string())?;
    bar.finish();
    let seconds = start.elapsed().as_secs_f64();
    if let Some(path) = out {
        let text = certificate::to_json(&cert, exact, seconds).to_string();
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    let undecided: Vec<String> = cert
        .undecided()
        .take(5)
        .map(|b| {
            let x = b.cell.sides();
            format!(
                "[{:.6}, {:.6}] x [{:.6}, {:.6}]",
                x[0].inf(),
                x[0].sup(),
                x[1].inf(),
                x[1].sup()
            )
        })
        .collect();
    output::emit(&format!(
        "nu = {}: {} boxes (deepest level {}), certified area {} of 4 pi^2, {} undecided, {seconds:.1} s: {}\n{}",
        exact.nu,
        cert.boxes.len(),
        cert.deepest_level(),
        cert.certified_area,
        cert.undecided().count(),
        if cert.certified {
            single_claim(&exact.nu, cert.frame, cert.step())
        } else if let Some(why) = cert.stopped {
            format!("{NOT_CERTIFIED}: {why}")
        } else {
            NOT_CERTIFIED.to_string()
        },
        if undecided.is_empty() {
            String::new()
        } else {
            format!("first undecided boxes: {}\n", undecided.join("; "))
        }
    ))?;
    outcome(cert.certified)
}

fn search_range(
    exact: &certificate::Exact,
    nu_max: &str,
    boxes: oddswim_core::certify::Options,
    halvings: u8,
    out: Option<&std::path::Path>,
) -> Result<(), String> {
    let p = exact.params()?;
    let hi = certificate::rational("nu_max", nu_max)?;
    let options = oddswim_core::certify::RangeOptions { boxes, halvings };
    let bar = output::Progress::new("certifying (per mille of the nu range settled)");
    let start = std::time::Instant::now();
    let width = |a: &BigRational, b: &BigRational| oddswim_core::Scalar::to_f64(&(b - a));
    let total = width(&p.nu, &hi);
    let mut range = oddswim_core::certify::RangeCertificate {
        slabs: Vec::new(),
        certified: true,
        symmetry: boxes.symmetry,
        frame: boxes.frame,
    };
    // One initial slab at a time, so that the file can be rewritten after each: a run that is
    // stopped leaves a certificate of the part of the range it finished.
    let cuts =
        oddswim_core::certify::range_cuts(&p.nu, &hi, boxes.frame).map_err(|e| e.to_string())?;
    for (a, b) in cuts {
        let done = width(&p.nu, &a) / total;
        let share = width(&a, &b) / total;
        let part = oddswim_core::certify::certify_range(&a, &b, &p.k, &p.ko, &options, &|g| {
            if let Some(f) = g.finished {
                // A log line per slab (the bar alone shows nothing when stderr is not a terminal).
                eprintln!(
                    "slab [{:.6}, {:.6}]: {}, {} boxes evaluated, {:.1} s",
                    g.slab.0,
                    g.slab.1,
                    if f.certified {
                        "certified"
                    } else if f.halved {
                        "a box undecided: halved"
                    } else {
                        "not certified"
                    },
                    f.boxes,
                    start.elapsed().as_secs_f64()
                );
            }
            bar.update(((done + g.settled * share) * 1000.0).round() as usize, 1000)
        })
        .map_err(|e| e.to_string())?;
        range.certified &= part.certified;
        range.slabs.extend(part.slabs);
        if let Some(path) = out {
            let end = if b == hi {
                nu_max.to_string()
            } else {
                b.to_string()
            };
            let text = certificate::range_to_json(
                &range,
                exact,
                &end,
                nu_max,
                start.elapsed().as_secs_f64(),
            );
            std::fs::write(path, text.to_string())
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
    }
    bar.finish();
    let seconds = start.elapsed().as_secs_f64();
    report_range(
        &format!(
            "nu in {}",
            certificate::range_text(&exact.nu, nu_max, range.frame)
        ),
        &range,
        Some(seconds),
    )
}

fn report_range(
    what: &str,
    range: &oddswim_core::certify::RangeCertificate,
    seconds: Option<f64>,
) -> Result<(), String> {
    let boxes: usize = range.slabs.iter().map(|s| s.certificate.boxes.len()).sum();
    let failed: Vec<String> = range
        .slabs
        .iter()
        .filter(|s| !s.certificate.certified)
        .map(|s| {
            format!(
                "[{}, {}] ({} undecided boxes)",
                s.lo,
                s.hi,
                s.certificate.undecided().count()
            )
        })
        .collect();
    output::emit(&format!(
        "{what}: {} slabs, {boxes} boxes (symmetry {}{}){}: {}\n{}",
        range.slabs.len(),
        range.symmetry.name(),
        frame_text(range.frame),
        seconds.map_or(String::new(), |t| format!(", {t:.1} s")),
        if range.certified {
            format!(
                "bracket-generating of step <= {} on the whole torus at every nu of the range (any k, ko)",
                range.step()
            )
        } else {
            NOT_CERTIFIED.to_string()
        },
        if failed.is_empty() {
            String::new()
        } else {
            format!("slabs not certified: {}\n", failed.join("; "))
        }
    ))?;
    outcome(range.certified)
}

/// How a report names a frame other than the body's.
fn frame_text(frame: oddswim_core::centroid::Frame) -> String {
    match frame {
        oddswim_core::centroid::Frame::Body => String::new(),
        f => format!(", frame {}", f.name()),
    }
}

/// What a certificate at one nu proves: at nu = 1 in the scaled centroid frame, the limit's rank
/// (the swimmer itself is not controllable there).
fn single_claim(nu: &str, frame: oddswim_core::centroid::Frame, step: u8) -> String {
    if certificate::is_limit(nu, frame) {
        format!(
            "the scaled centroid frame's family up to degree {step} has rank 5 on the whole \
             torus at nu = 1, the limit nu -> 1 (any k, ko; the swimmer itself does not move its \
             centroid at nu = 1)"
        )
    } else {
        format!("bracket-generating of step <= {step} on the whole torus (any k, ko)")
    }
}

/// The verdict of a sample check: it can find a fault, never prove the claim.
fn report_sample(
    what: &str,
    holds: bool,
    failed: usize,
    checked: certificate::Checked,
) -> Result<(), String> {
    output::emit(&format!(
        "{what}: a sample of {} of {} claims re-enclosed, {failed} fail or claim nothing; tiling \
         and covering checked in full: {}\n",
        checked.enclosed,
        checked.claims,
        if holds {
            "the sample found no fault (a sample is not the proof: check without --sample for it)"
        } else {
            NOT_CERTIFIED
        }
    ))?;
    outcome(holds)
}

fn arithmetic_named(name: &str) -> Result<oddswim_core::certify::Arithmetic, String> {
    match name {
        "reference" => Ok(oddswim_core::certify::Arithmetic::Reference),
        "fast" => Ok(oddswim_core::certify::Arithmetic::Fast),
        other => Err(format!(
            "--arithmetic must be reference or fast, got {other:?}"
        )),
    }
}

fn check_certificate(
    path: &std::path::Path,
    arithmetic: oddswim_core::certify::Arithmetic,
    sample: Option<certificate::Sample>,
) -> Result<(), String> {
    let text = proof::read_text(path)?;
    if certificate::is_range(&text) {
        let bar = output::Progress::new("re-verifying slabs");
        let checked = certificate::check_range_progress(&text, arithmetic, sample, &|done, n| {
            bar.update(done, n)
        });
        bar.finish();
        let (lo, hi, range, checked) = checked?;
        let what = format!(
            "{}: nu in {}",
            path.display(),
            certificate::range_text(&lo, &hi, range.frame)
        );
        if !checked.is_full() {
            let failed = range
                .slabs
                .iter()
                .map(|s| s.certificate.undecided().count());
            return report_sample(&what, range.certified, failed.sum(), checked);
        }
        return report_range(&what, &range, None);
    }
    let (exact, cert, checked) = certificate::check_sample(&text, arithmetic, sample)?;
    if !checked.is_full() {
        let what = format!("{}: nu = {}", path.display(), exact.nu);
        return report_sample(&what, cert.certified, cert.undecided().count(), checked);
    }
    let failed = cert.undecided_indices();
    let overlaps = oddswim_core::certify::overlaps(&cert.boxes);
    output::emit(&format!(
        "{}: nu = {}, {} boxes, {} fail to re-verify, {} overlapping pairs, re-verified area {} of 4 pi^2 \
         (symmetry {}{}): {}\n",
        path.display(),
        exact.nu,
        cert.boxes.len(),
        failed.len(),
        overlaps.len(),
        cert.certified_area,
        cert.symmetry.name(),
        frame_text(cert.frame),
        if cert.certified {
            format!(
                "certificate holds: {} (recomputed)",
                single_claim(&exact.nu, cert.frame, cert.step())
            )
        } else {
            NOT_CERTIFIED.to_string()
        }
    ))?;
    if let Some(&n) = failed.first() {
        let b = &cert.boxes[n];
        eprintln!(
            "first failing box: index {n}, level {}, (i, j) = ({}, {}), columns {:?}, enclosure [{:e}, {:e}]",
            b.cell.level, b.cell.i, b.cell.j, b.columns, b.enclosure.inf(), b.enclosure.sup()
        );
    }
    outcome(cert.certified)
}

/// `--check-all`: every range file of the folder re-verified, a line each as it is done, and
/// the theorem they prove together last.
fn check_folder(
    dir: &std::path::Path,
    arithmetic: oddswim_core::certify::Arithmetic,
    sample: Option<certificate::Sample>,
) -> Result<(), String> {
    let line = |p: &proof::Part| {
        let steps: Vec<String> = p
            .steps
            .iter()
            .map(|(s, step)| format!("step <= {step} on {}", s.text()))
            .collect();
        let what = if p.checked.is_full() {
            format!("every one of {} claims re-enclosed", p.checked.claims)
        } else {
            format!(
                "a sample of {} of {} claims re-enclosed",
                p.checked.enclosed, p.checked.claims
            )
        };
        format!(
            "{}: nu in {}, {} boxes (symmetry {}, frame {}), {what}, tiling and covering checked \
             in full: {}\n",
            p.file.display(),
            p.span.text(),
            p.boxes,
            p.symmetry,
            p.frame,
            if p.holds {
                steps.join(", ")
            } else {
                NOT_CERTIFIED.to_string()
            }
        )
    };
    let mut failed_to_write = None;
    let bar = output::Progress::new("re-verifying the slabs of a file");
    let whole = proof::check_all(
        dir,
        arithmetic,
        sample,
        |p| {
            if let Err(e) = bar.suspend(|| output::emit(&line(p))) {
                failed_to_write.get_or_insert(e);
            }
        },
        &|_, done, slabs| bar.update(done, slabs),
    );
    bar.finish();
    let whole = whole?;
    if let Some(e) = failed_to_write {
        return Err(e);
    }
    output::emit(&format!("{}\n", whole.theorem()))?;
    outcome(whole.holds)
}

/// The process-wide Ctrl-C flag, installed once: SIGINT sets it, and the long loops poll it.
fn interrupt_flag() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let handler_flag = flag.clone();
        // If a handler cannot be installed, Ctrl-C keeps its default action (the process ends).
        let _ = ctrlc::set_handler(move || handler_flag.store(true, Ordering::Relaxed));
        flag
    })
    .clone()
}

/// Exit status after Ctrl-C, as shells report a process ended by SIGINT.
pub const EXIT_INTERRUPTED: i32 = 130;

/// Run the command line `args` (the program name first); returns the exit status:
/// 0 on success, 1 when `certify` does not certify, 2 for bad arguments or failed work (with a message on stderr), 130 after Ctrl-C.
pub fn run_from(args: Vec<String>) -> i32 {
    oddswim_core::cancel::configure_pool();
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version land here too, with status 0.
            let _ = e.print();
            return e.exit_code();
        }
    };
    let flag = interrupt_flag();
    flag.store(false, Ordering::Relaxed);
    match oddswim_core::cancel::with_flag(flag.clone(), || run(cli)) {
        Ok(()) => 0,
        Err(_) if flag.load(Ordering::Relaxed) => {
            eprintln!("interrupted");
            EXIT_INTERRUPTED
        }
        Err(msg) if msg == NOT_CERTIFIED => 1,
        Err(msg) => {
            eprintln!("error: {msg}");
            2
        }
    }
}
