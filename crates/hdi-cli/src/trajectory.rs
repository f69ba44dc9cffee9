//! `trajectory.csv`: the state and the pad quantities at every output sample.

use std::io::{self, Write};

use hdi_slider::{Trajectory, regime_name};

/// The columns of the slider's state, before the per-pad columns.
pub const STATE_COLUMNS: [&str; 4] = ["t_s", "z_m", "pitch_rad", "roll_rad"];

/// The per-pad columns, `{}` standing for the pad number 1 to 3.
pub const PAD_COLUMNS: [&str; 5] = ["gap{}_m", "disk{}_m", "regime{}", "fz{}_N", "pc{}_Pa"];

/// The header of `trajectory.csv`: t_s, z_m, pitch_rad, roll_rad, then for pads 1, 2,
/// 3: gap (g_i [m]), disk height under the pad (z_di [m]), regime (`flying`,
/// `diving`, `contacting`, `jumping`), vertical pad force (F_zi [N]) and contact
/// pressure (p_c [Pa]).
#[must_use]
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = STATE_COLUMNS.iter().map(|s| (*s).to_owned()).collect();
    for pad in 1..=3 {
        for c in PAD_COLUMNS {
            h.push(c.replace("{}", &pad.to_string()));
        }
    }
    h
}

/// Writes `traj` as CSV, one row per sample, floats in shortest round-trip form.
///
/// # Errors
/// The first I/O error of `out`.
pub fn write_csv(traj: &Trajectory, out: &mut dyn Write) -> io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(header())?;
    let mut row: Vec<String> = Vec::with_capacity(4 + 15);
    for k in 0..traj.len() {
        row.clear();
        for v in [traj.t[k], traj.z[k], traj.pitch[k], traj.roll[k]] {
            row.push(format!("{v:e}"));
        }
        for i in 0..3 {
            row.push(format!("{:e}", traj.gap[i][k]));
            row.push(format!("{:e}", traj.disk[i][k]));
            row.push(regime_name(traj.regime[i][k]).to_owned());
            row.push(format!("{:e}", traj.force_z[i][k]));
            row.push(format!("{:e}", traj.pressure[i][k]));
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}
