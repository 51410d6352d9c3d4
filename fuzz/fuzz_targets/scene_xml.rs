//! Fuzzes the scene loader: any text either loads or fails with an error
//! (never a panic), and a scene that loads evaluates to finite matrices at
//! t = 0 and t = 1e6, the same walked or compiled (`EvalPlan`).
#![no_main]

use std::path::Path;

use cena_scene::{LoadOptions, load_str_with};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // A folder that does not exist: includes fail cleanly, nothing is read.
    let path = Path::new("/nonexistent-cena-fuzz/scene.xml");
    let opts = LoadOptions { check_files: false };
    match load_str_with(text, path, &opts) {
        Err(e) => {
            let _ = e.render_with(Some((path, text)));
        }
        Ok(scene) => {
            let plan = scene.eval_plan(None);
            let mut compiled = Vec::new();
            for t in [0.0, 1.0e6] {
                let walked = scene.world_transforms(t);
                scene.world_transforms_parallel(t, &plan, &mut compiled);
                assert_eq!(compiled, walked, "compiled and walked differ at t={t}");
                for i in walked {
                    assert!(i.world.is_finite(), "world matrix not finite at t={t}");
                    assert!(i.normal_matrix().is_finite(), "normal matrix not finite at t={t}");
                }
                for c in scene.curves(t) {
                    assert!(c.parent_world.is_finite());
                }
            }
        }
    }
});
