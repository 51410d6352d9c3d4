//! The table that shares one allocation among every model of the same
//! material ([`Materials`]). It is apart from the loader's other state
//! because it is a self-contained cache: nothing else in loading touches
//! its entries, and the colour state ([`crate::color_state`]) uses it too.

use std::collections::HashMap;
use std::sync::Arc;

use crate::model::Material;

/// The distinct materials of one load, each in one shared allocation that
/// every model with that material points to ([`crate::Model::material`]):
/// a million models of one colour hold one material.
#[derive(Default)]
pub(crate) struct Materials {
    /// The material handed out last: models mostly repeat their
    /// neighbour's, which then costs one comparison.
    last: Option<Arc<Material>>,
    /// Every distinct one, by its bits, up to [`MAX_SHARED_MATERIALS`].
    seen: HashMap<[u32; 13], Arc<Material>>,
}

/// Past this many distinct materials (a scene of a colour per model)
/// new ones are no longer remembered, so the table stays small; they are
/// then shared only with their neighbours.
const MAX_SHARED_MATERIALS: usize = 4096;

impl Materials {
    /// The shared allocation of `m`: one that holds exactly its bits (so
    /// `-0.0` and `0.0` stay apart, as they were in each model's copy).
    pub fn intern(&mut self, m: Material) -> Arc<Material> {
        let key = material_bits(&m);
        if let Some(last) = &self.last
            && material_bits(last) == key
        {
            return last.clone();
        }
        let shared = match self.seen.get(&key) {
            Some(a) => a.clone(),
            None => {
                let a = Arc::new(m);
                if self.seen.len() < MAX_SHARED_MATERIALS {
                    self.seen.insert(key, a.clone());
                }
                a
            }
        };
        self.last = Some(shared.clone());
        shared
    }
}

/// A material's numbers as bits, its key in [`Materials`].
fn material_bits(m: &Material) -> [u32; 13] {
    let mut k = [0; 13];
    let vs = [m.diffuse, m.ambient, m.specular, m.emissive];
    for (i, v) in vs.iter().enumerate() {
        k[3 * i] = v.x.to_bits();
        k[3 * i + 1] = v.y.to_bits();
        k[3 * i + 2] = v.z.to_bits();
    }
    k[12] = m.shininess.to_bits();
    k
}
