//! `trajectory.csv`: the state and the pad quantities at every output sample, one
//! column per [`Trajectory::columns`] under its name.

use std::io::{self, Write};

use hdi::slider::{Column, Trajectory, regime_name};

/// Writes `traj` as CSV, one row per sample: the header of
/// [`Trajectory::column_names`], floats in shortest round-trip exponent form, regimes
/// by name (`flying`, `diving`, `contacting`, `jumping`).
///
/// # Errors
/// The first I/O error of `out`.
pub fn write_csv(traj: &Trajectory, out: &mut dyn Write) -> io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(Trajectory::column_names())?;
    let columns = traj.columns();
    let mut row: Vec<String> = Vec::with_capacity(columns.len());
    for k in 0..traj.len() {
        row.clear();
        for c in &columns {
            row.push(match c {
                Column::Values(v) => format!("{:e}", v[k]),
                Column::Regimes(r) => regime_name(r[k]).to_owned(),
            });
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}
