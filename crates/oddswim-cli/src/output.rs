//! Writing results and showing progress.

use indicatif::{ProgressBar, ProgressStyle};
use oddswim_core::Swimmer;
use rayon::prelude::*;
use std::io::Write;
use std::path::Path;

/// Run `work` with a progress bar on stderr (hidden when stderr is not a terminal).
pub fn with_progress<T>(len: u64, what: &str, work: impl FnOnce(&(dyn Fn() + Sync)) -> T) -> T {
    let bar = ProgressBar::new(len);
    if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} {elapsed}") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    let out = work(&|| bar.inc(1));
    bar.finish_and_clear();
    out
}

/// det L row by row (rows are alpha_p1), each row in parallel with the others.
pub fn grid_rows(s: &Swimmer, axis: &[f64], tick: &(dyn Fn() + Sync)) -> Result<Vec<f64>, String> {
    let rows: Result<Vec<Vec<f64>>, String> = axis
        .par_iter()
        .map(|&b| {
            let row = s.det_l_grid(axis, &[b]).map_err(|e| e.to_string());
            tick();
            row
        })
        .collect();
    Ok(rows?.concat())
}

fn npy_bytes(shape: (usize, usize), data: &[f64]) -> Vec<u8> {
    let mut header = format!(
        "{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}",
        shape.0, shape.1
    );
    // Magic (6) + version (2) + length (2) + header must be a multiple of 64, ending in '\n'.
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for v in data {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

pub fn write_grid(path: &Path, axis: &[f64], values: &[f64]) -> Result<(), String> {
    let n = axis.len();
    let bytes = match path.extension().and_then(|e| e.to_str()) {
        Some("npy") => npy_bytes((n, n), values),
        Some("csv") => {
            let mut s = String::from("alpha_m1,alpha_p1,det_l\n");
            for (i, b) in axis.iter().enumerate() {
                for (j, a) in axis.iter().enumerate() {
                    s.push_str(&format!("{a:.17e},{b:.17e},{:.17e}\n", values[i * n + j]));
                }
            }
            s.into_bytes()
        }
        _ => {
            return Err(format!(
                "--out must end in .npy or .csv, got {}",
                path.display()
            ))
        }
    };
    std::fs::File::create(path)
        .and_then(|mut f| f.write_all(&bytes))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}
