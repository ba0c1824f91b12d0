//! What the small test models of these tests share: their description header and, for
//! generic ones (a `static` cannot be generic), a table cache per call.
use fmu_src::{DefaultExperiment, ModelInfo, TableCache};

/// A model description header named `name`: 0 s to 1 s in 0.1 s steps, no log categories.
pub const fn info(name: &'static str, description: &'static str) -> ModelInfo {
    ModelInfo {
        model_name: name,
        model_identifier: name,
        description,
        author: "tests",
        version: "0",
        license: "MIT",
        default_experiment: Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: None,
            step_size: 0.1,
        }),
        log_categories: &[],
    }
}

/// A fresh table cache leaked for each call: for generic test models, whose table is then
/// never shared between instances (which the tests that use it do not need).
#[allow(dead_code)] // not every test file has a generic model
pub fn leaked_cache<M>() -> &'static TableCache<M> {
    Box::leak(Box::new(TableCache::new()))
}
