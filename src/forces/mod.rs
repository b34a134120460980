//! Force elements of the ATB-style multibody occupant, as pure per-step functions.
//!
//! Everything is SI (m, N, N m, rad, s). The per-step functions take poses and velocities and return
//! forces and torques to apply; none of them allocates. Stateful laws (contact and belt hysteresis)
//! keep their history in a caller-owned [`contact::ContactState`].
//!
//! * [`function`]: ATB force-deflection functions (constant, polynomial, table).
//! * [`ellipsoid`]: plane-ellipsoid and ellipsoid-ellipsoid penetration.
//! * [`section`]: plane-ellipsoid contact over the section clipped to the plane's parallelogram (ATB's edge test).
//! * [`contact`]: loading/unloading (R, G) and rate-dependent contact laws, Coulomb friction.
//! * [`joint`]: joint resistance torques (flexure, torsion, pin; stops, viscous, Coulomb).
//! * [`joint_function`]: ATB joint-torque functions (E.7), flexure torque tables of angle and azimuth.
//! * [`belt`]: harness belts through routing points.
//! * [`wind`]: windblast pressure and loaded area (ATB's grid and entire-area methods).
//! * [`wind_refresh`]: the wind grid's geometry held between refreshes, refreshed on motion.

pub mod belt;
pub mod contact;
pub mod ellipsoid;
pub mod function;
pub mod joint;
pub mod joint_function;
pub mod section;
pub mod wind;
pub mod wind_refresh;
