//! Hertz contact of a sphere on a flat: the contact stiffness and pressure of a
//! slider pad on the disk (paper §IV, model.md §7).
//!
//! This crate holds the elastic laws only: [`Material`]s and their
//! [`reduced_modulus`], and [`Hertz`], a sphere of radius `R` on a flat, with the
//! contact radius, indentation, secant and tangent stiffness, the nonlinear law
//! `W(δ)` and its inverse, and the mean and peak pressures. Every law has an
//! inverse (`load_for_*`). Meniscus forces, regimes and damping live in
//! `hdi-forces`; the statics that give each pad its load live in `hdi-slider`.
//! [`PrintedHertz`] keeps the paper's printed (garbled) formulas for comparison.
//!
//! # Quick Start
//!
//! The paper's check: an AlTiC pad of radius 5 mm on glass, loaded by a third of
//! the 1 mN suspension load plus the meniscus force `F_m = 2πRγ(1 + cos θ_c)`
//! (γ = 25 mJ/m², θ_c = 0).
//!
//! ```
//! use hdi_hertz::{Hertz, Material};
//! use std::f64::consts::PI;
//!
//! let radius = 5e-3; // R [m]
//! let pad = Hertz::from_materials(&Material::ALTIC, &Material::GLASS, radius)?;
//! let f_m = 2.0 * PI * radius * 25e-3 * (1.0 + 0f64.cos()); // F_m [N]
//! let w = 1e-3 / 3.0 + f_m; // W = F/3 + F_m = 1.904 mN
//! let c = pad.at_load(w)?;
//! assert!((c.secant_stiffness - 4.168e5).abs() < 0.0005e5); // k_d [N/m]; paper: 4.17e5
//! assert!((c.contact_radius - 4.779e-6).abs() < 0.0005e-6); // a_H [m]
//! assert!((c.indentation - 4.569e-9).abs() < 0.0005e-9); // δ [m]
//! // The raw laws, for hot loops: no Result, no panic, no NaN.
//! assert_eq!(pad.indentation(w), c.indentation);
//! assert!((pad.load(c.indentation) - w).abs() < 1e-15);
//! # Ok::<(), hdi_hertz::HertzError>(())
//! ```
//!
//! # Conventions
//!
//! - SI units on plain `f64`: loads W \[N\], lengths a, δ, R \[m\], moduli E, E* and
//!   pressures \[Pa\], stiffnesses \[N/m\].
//! - Loads and indentations are compressive and positive. The raw laws treat a
//!   negative or NaN argument as zero (a contact cannot pull) and return zero
//!   there; [`Hertz::at_load`] rejects it with a [`HertzError`].
//! - `δ` is the approach of distant points of the two bodies (the pad's
//!   indentation into the disk); `a_H` the radius of the contact circle.
//! - The stiffness `k_d = W/δ` is the *secant* stiffness (paper eq. 10); the
//!   tangent `dW/dδ` is 3/2 of it.
//!
//! # References
//!
//! - H. Matsuoka, S. Fukui, T. Kato, "Influence of the meniscus force for contact
//!   recording head dynamics over a randomly undulating disk surface", IEEE Trans.
//!   Magn.: §IV, eqs. (10)–(12), and the check number `k_d = 4.17e5 N/m`.
//! - K. L. Johnson, *Contact Mechanics*, Cambridge University Press (1985), §4.2,
//!   eqs. (4.22)–(4.24): `a = (3PR/4E*)^{1/3}`, `δ = a²/R`, `p_0 = 3P/(2πa²)`.
//! - The project's specification, `model.md` §7 (why the printed formulas are
//!   taken as garbled).

mod error;
mod hertz;
mod material;
pub mod printed;

pub use error::HertzError;
pub use hertz::{Hertz, HertzContact};
pub use material::{Material, reduced_modulus};
pub use printed::PrintedHertz;

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
