//! Forces on one pad of a contact slider: the four regimes, the meniscus bridge and
//! its state machine, and the contact law (paper §III, model.md §5–6).
//!
//! A pad at gap `g` above the local disk surface, over a lubricant film of thickness
//! `h`, is [flying, diving, contacting or jumping](Regime). A [`Meniscus`] bridge
//! forms when the pad touches the film and lasts until it is stretched to the
//! [rupture distance](Meniscus::rupture_distance) `d_r`. [`PadLaw`] holds every
//! parameter of one pad and gives its [force](PadLaw::force) in each regime, the
//! [switching functions](PadLaw::switching) that an integrator watches, and the
//! [discrete update](PadLaw::update) at an event. Contact stiffness comes from
//! `hdi-hertz`; the slider's equations of motion are `hdi-slider`'s.
//!
//! # Quick Start
//!
//! ```
//! use hdi_forces::{
//!     ContactLaw, Meniscus, PadLaw, Regime, RuptureCriterion, Tilt, Transition, contact_damping,
//! };
//!
//! // The baseline bridge: R = 5 mm, γ = 25 mJ/m², θ_c = 0, h = 2 nm.
//! let meniscus = Meniscus::new(5e-3, 25e-3, 0.0, 2e-9)?;
//! let (k_d, m) = (4.168e5, 1.6e-6); // contact stiffness [N/m] (hdi-hertz), slider mass [kg]
//! let contact = ContactLaw::Linear { stiffness: k_d, damping: contact_damping(0.1, k_d, m) };
//! let pad = PadLaw::new(meniscus, contact, 0.3, [10.0, 0.0], Tilt::Vertical, RuptureCriterion::Neck)?;
//! assert!((pad.rupture_distance() - 431e-9).abs() < 1e-9); // d_r ≈ 431 nm
//!
//! // A pad coming down from 5 nm: flying, then a bridge forms as it touches the film.
//! let mut state = pad.initial_state(5e-9);
//! assert_eq!(state.regime, Regime::Flying);
//! assert_eq!(pad.force(5e-9, -0.01, &state, 0.0).z, 0.0);
//! assert_eq!(pad.update(2e-9, &mut state, 1e-7), [Transition::BridgeFormed]);
//! assert_eq!(pad.force(2e-9, -0.01, &state, 1e-7).z, -pad.full_force());
//!
//! // At rest on a flat disk with a third of 1 mN: the Hertz indentation, 4.569 nm.
//! let g = pad.static_gap(1e-3 / 3.0);
//! assert!((g + 4.569e-9).abs() < 0.001e-9);
//! let f = pad.force(g, 0.0, &state, 0.0);
//! assert!((f.z - 1e-3 / 3.0).abs() < 1e-15);
//! assert!((f.x + 0.3 * f.contact).abs() < 1e-15); // friction −μ F_c along −x (κ = 0)
//! # Ok::<(), hdi_forces::ForcesError>(())
//! ```
//!
//! # Conventions
//!
//! - SI units on plain `f64`: m, s, N, J/m², rad.
//! - Forces act on the pad, in the slider body frame of model.md §1: `z` up, away
//!   from the disk, `x` toward the leading edge. A meniscus pulls down (`F_z < 0`).
//! - Gap `g = z_p − z_d` \[m\]: the pad bottom's height above the local disk surface;
//!   negative is indentation `δ = −g`. Separation from the film `d = g − h`.
//! - Boundary sides (model.md §9): `g = 0` is contacting, `g = h` is diving,
//!   `d = d_r` is still jumping (a bridge ruptures when `g − h − d_r > 0`).
//! - The contact force is clamped to `F_c ≥ 0`; friction vanishes with it.
//! - Friction opposes the disk's motion relative to the pad along `(cos κ, sin κ)`,
//!   `κ = atan2(U, V)`: `F_x = −μ F_c cos κ`, `F_y = −μ F_c sin κ` (paper eq. 8).
//!
//! # References
//!
//! - H. Matsuoka, S. Fukui, T. Kato, "Influence of the meniscus force for contact
//!   recording head dynamics over a randomly undulating disk surface", IEEE Trans.
//!   Magn.: §III, eqs. (5)–(9), and Fig. 6 (the four regimes).
//! - The project's specification, `model.md` §5 (regimes, bridge state machine),
//!   §6 (force laws, the derivation of `G(d)`, rupture, tilt, continuity table),
//!   §7 (contact damping), §8 (switching functions), §9 (boundary sides).
//! - Y. Lian, C. Thornton, M. J. Adams, "A theoretical study of the liquid bridge
//!   forces between two rigid spherical bodies", J. Colloid Interface Sci. 161 (1993)
//!   138–147: the rupture distance `(1 + θ_c/2) V^{1/3}`.
//! - K. H. Hunt, F. R. E. Crossley, "Coefficient of restitution interpreted as
//!   damping in vibroimpact", J. Appl. Mech. 42 (1975) 440–445.

mod contact;
mod error;
mod meniscus;
mod pad;
mod regime;
mod tilt;

pub use contact::{ContactLaw, contact_damping, contact_damping_checked};
pub use error::ForcesError;
pub use meniscus::{Meniscus, RuptureCriterion};
pub use pad::{PadForce, PadLaw, PadState};
pub use regime::{Regime, Transition, regime};
pub use tilt::Tilt;

/// The examples of the crate's README.md, run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
