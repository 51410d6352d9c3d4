//! Repairing a command whose numbers are in the wrong order.
//!
//! Kits carry typos such as `generator sphere 8 8 1 sphere.3d` (radius 1,
//! slices 8, stacks 8, written stacks first). The rule: a command that the
//! generator's own argument parser refuses as written, and for which
//! exactly one other order of its numeric parameters is accepted, is run
//! in that order, with a note. With no valid order, or several, the
//! command stays refused, with the parser's message.

use cena_source::Source;

use crate::words::parse_shape;

/// At most this many numbers are permuted (6! = 720 orders).
const MAX_NUMBERS: usize = 6;

/// What checking a command's parameters (primitive and parameters, no
/// output file) found.
#[derive(Debug, Clone, PartialEq)]
pub enum Checked {
    /// Valid as written.
    Valid,
    /// Invalid as written; this order of the same words is the only valid one.
    Reordered {
        /// The words in the valid order.
        params: Vec<String>,
        /// The parser's message for the words as written.
        why: String,
    },
    /// Invalid, with the parser's message (and how many orders would be
    /// valid, when more than one).
    Invalid {
        /// The parser's message for the words as written.
        why: String,
        /// How many other orders of the numbers are valid (0, or 2 and
        /// more: with exactly one the command is [`Checked::Reordered`]).
        valid_orders: usize,
    },
}

/// Checks `params` (`["sphere", "8", "8", "1"]`) with the generator's own
/// parser, trying the other orders of its numbers when it is refused; a
/// `.patch` file it names is read from `source`.
pub fn check(source: &dyn Source, params: &[String]) -> Checked {
    let why = match parse_shape(source, params) {
        Ok(_) => return Checked::Valid,
        Err(e) => crate::full_message(&e),
    };
    let slots: Vec<usize> = (1..params.len())
        .filter(|&i| params[i].trim().parse::<f64>().is_ok())
        .collect();
    if slots.len() < 2 || slots.len() > MAX_NUMBERS {
        return Checked::Invalid {
            why,
            valid_orders: 0,
        };
    }
    let values: Vec<String> = slots.iter().map(|&i| params[i].clone()).collect();
    let mut orders: Vec<Vec<String>> = Vec::new();
    permutations(&values, &mut |perm| {
        if perm == values.as_slice() || orders.iter().any(|o| o.as_slice() == perm) {
            return;
        }
        let mut candidate = params.to_vec();
        for (&slot, v) in slots.iter().zip(perm) {
            candidate[slot] = v.clone();
        }
        if parse_shape(source, &candidate).is_ok() {
            orders.push(perm.to_vec());
        }
    });
    match orders.as_slice() {
        [only] => {
            let mut fixed = params.to_vec();
            for (&slot, v) in slots.iter().zip(only) {
                fixed[slot] = v.clone();
            }
            Checked::Reordered { params: fixed, why }
        }
        _ => Checked::Invalid {
            why,
            valid_orders: orders.len(),
        },
    }
}

/// Calls `f` with every permutation of `items` (Heap's algorithm).
fn permutations(items: &[String], f: &mut impl FnMut(&[String])) {
    let mut a = items.to_vec();
    let n = a.len();
    let mut c = vec![0usize; n];
    f(&a);
    let mut i = 0;
    while i < n {
        if c[i] < i {
            if i % 2 == 0 {
                a.swap(0, i);
            } else {
                a.swap(c[i], i);
            }
            f(&a);
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    fn check(params: &[String]) -> Checked {
        super::check(&cena_source::Memory::new(), params)
    }

    #[test]
    fn valid_commands_are_left_alone() {
        assert_eq!(check(&w("sphere 1 10 10")), Checked::Valid);
        assert_eq!(check(&w("cone 1 2 4 3")), Checked::Valid);
    }

    #[test]
    fn the_one_valid_order_is_found() {
        match check(&w("sphere 8 8 1")) {
            Checked::Reordered { params, why } => {
                assert_eq!(params, w("sphere 1 8 8"));
                assert!(why.contains("STACKS"), "{why}");
            }
            other => panic!("{other:?}"),
        }
        // A torus written tube radius first: only R > r is valid.
        match check(&w("torus 0.5 2 16 16")) {
            Checked::Reordered { params, .. } => assert_eq!(params, w("torus 2 0.5 16 16")),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn several_valid_orders_choose_none() {
        // Slices >= 3 and stacks >= 1 leave several orders of 4 3 1 2.
        match check(&w("cone 4 3 1 2")) {
            Checked::Invalid { valid_orders, why } => {
                assert!(valid_orders > 1, "{valid_orders}");
                assert!(why.contains("SLICES"), "{why}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn commands_no_order_can_fix_keep_the_parsers_message() {
        match check(&w("sphere 1 10")) {
            Checked::Invalid { why, valid_orders } => {
                assert!(
                    why.contains("sphere") && why.contains("RADIUS SLICES STACKS"),
                    "{why}"
                );
                assert_eq!(valid_orders, 0);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn heaps_algorithm_visits_every_order() {
        let mut seen = Vec::new();
        permutations(&w("a b c"), &mut |p| seen.push(p.join("")));
        seen.sort();
        assert_eq!(seen, ["abc", "acb", "bac", "bca", "cab", "cba"]);
    }
}
