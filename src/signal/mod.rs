//! Signal processing on sampled curves: the SAE J211 CFC filter (`cfc`), test-data reduction
//! (`reduce`: accelerometer pair -> C.G. displacement), turn detection on a curve (`turns`).

pub mod cfc;
pub mod reduce;
pub mod turns;
