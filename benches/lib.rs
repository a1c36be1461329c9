//! Nothing here: the package holds the criterion benchmarks of `core.rs` (a package needs a
//! library or a binary target besides its benches).
