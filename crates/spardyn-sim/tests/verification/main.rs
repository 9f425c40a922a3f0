//! Verification of the coupled 6-DOF simulation against properties that hold whatever the
//! paper says: free decay at the eigen periods, the linear case
//! against the frequency-domain solution, energy conservation without damping, second-order
//! convergence in time, still water at rest, and the symmetry of the response under the wave
//! heading. One test binary, one module per property; every tolerance is stated beside its
//! assertion with its reason, and each test writes its measured figures to stderr
//! (`cargo test -p spardyn-sim --test verification -- --nocapture`).
mod convergence;
mod energy;
mod free_decay;
mod line_table;
mod linear_response;
mod mirror;
mod still_water;
mod support;
