//! [`Few`]: a list that holds a single element without a heap block.
//!
//! Nearly every group of a big scene has one transform and one model; as
//! `Vec`s they cost two heap blocks a group (48 and 96 bytes with malloc's
//! headers, for a million groups 140 MB and two million allocations while
//! loading). A `Few` keeps one element inside the node and moves to a
//! `Vec` only from the second on (issue 22, docs/performance.md "Huge
//! scenes").

use std::fmt;
use std::ops::{Deref, DerefMut};

/// A group's transforms or models ([`crate::Node::transforms`],
/// [`crate::Node::models`]): a list that keeps one element inline and more
/// in a `Vec`. Read it as a slice (`len`, indexing, `iter`, `first`,
/// `for x in &few`); build it with [`Few::push`], `collect` or
/// `Few::from(vec![…])`. Compares equal to a `Vec`, slice or array with
/// the same elements, and prints as they do.
#[derive(Clone)]
pub struct Few<T>(Repr<T>);

#[derive(Clone)]
enum Repr<T> {
    /// Exactly one element, inline.
    One(T),
    /// Any other number (none: an empty `Vec`, which allocates nothing).
    Many(Vec<T>),
}

impl<T> Few<T> {
    /// An empty list (no allocation).
    pub const fn new() -> Self {
        Few(Repr::Many(Vec::new()))
    }

    /// Adds `x` at the end: the first element is kept inline, the second
    /// moves both into a `Vec` of exactly two.
    pub fn push(&mut self, x: T) {
        match &mut self.0 {
            Repr::Many(v) if v.is_empty() => self.0 = Repr::One(x),
            Repr::Many(v) => v.push(x),
            Repr::One(_) => {
                let Repr::One(first) = std::mem::replace(&mut self.0, Repr::Many(Vec::new()))
                else {
                    unreachable!()
                };
                self.0 = Repr::Many(vec![first, x]);
            }
        }
    }

    /// The elements as a slice.
    pub fn as_slice(&self) -> &[T] {
        match &self.0 {
            Repr::One(x) => std::slice::from_ref(x),
            Repr::Many(v) => v,
        }
    }

    /// The elements as a mutable slice.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        match &mut self.0 {
            Repr::One(x) => std::slice::from_mut(x),
            Repr::Many(v) => v,
        }
    }

    /// Removes every element.
    pub fn clear(&mut self) {
        self.0 = Repr::Many(Vec::new());
    }

    /// The elements as a `Vec` (one element: a new block of one).
    pub fn into_vec(self) -> Vec<T> {
        match self.0 {
            Repr::One(x) => vec![x],
            Repr::Many(v) => v,
        }
    }

    /// Keeps the elements in the least memory: one inline, more in a block
    /// of exactly their number. A new block, not `shrink_to_fit`: shrinking
    /// in place leaves the block's tail as a small free chunk that malloc
    /// seldom hands out again (see `loader::add_node`).
    pub(crate) fn fit(&mut self) {
        if let Repr::Many(v) = &mut self.0 {
            if v.len() == 1 {
                let x = v.pop().expect("one element");
                self.0 = Repr::One(x);
            } else if v.capacity() > v.len() {
                let mut exact = Vec::with_capacity(v.len());
                exact.append(v);
                *v = exact;
            }
        }
    }
}

impl<T> Default for Few<T> {
    fn default() -> Self {
        Few::new()
    }
}

impl<T> Deref for Few<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T> DerefMut for Few<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        self.as_mut_slice()
    }
}

impl<T> AsRef<[T]> for Few<T> {
    fn as_ref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T: fmt::Debug> fmt::Debug for Few<T> {
    /// As a `Vec` of the same elements.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.as_slice().fmt(f)
    }
}

impl<T: PartialEq> PartialEq for Few<T> {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: PartialEq> PartialEq<Vec<T>> for Few<T> {
    fn eq(&self, other: &Vec<T>) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: PartialEq> PartialEq<Few<T>> for Vec<T> {
    fn eq(&self, other: &Few<T>) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: PartialEq> PartialEq<[T]> for Few<T> {
    fn eq(&self, other: &[T]) -> bool {
        self.as_slice() == other
    }
}

impl<T: PartialEq> PartialEq<&[T]> for Few<T> {
    fn eq(&self, other: &&[T]) -> bool {
        self.as_slice() == *other
    }
}

impl<T: PartialEq, const N: usize> PartialEq<[T; N]> for Few<T> {
    fn eq(&self, other: &[T; N]) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T> From<Vec<T>> for Few<T> {
    /// One element moves inline (and its block is freed).
    fn from(v: Vec<T>) -> Self {
        let mut few = Few(Repr::Many(v));
        if few.len() == 1 {
            few.fit();
        }
        few
    }
}

impl<T, const N: usize> From<[T; N]> for Few<T> {
    fn from(a: [T; N]) -> Self {
        a.into_iter().collect()
    }
}

impl<T> From<Few<T>> for Vec<T> {
    fn from(f: Few<T>) -> Self {
        f.into_vec()
    }
}

impl<T> FromIterator<T> for Few<T> {
    fn from_iter<I: IntoIterator<Item = T>>(iter: I) -> Self {
        let mut iter = iter.into_iter();
        let Some(first) = iter.next() else {
            return Few::new();
        };
        match iter.next() {
            None => Few(Repr::One(first)),
            Some(second) => {
                let mut v = Vec::with_capacity(2 + iter.size_hint().0);
                v.push(first);
                v.push(second);
                v.extend(iter);
                Few(Repr::Many(v))
            }
        }
    }
}

impl<T> Extend<T> for Few<T> {
    fn extend<I: IntoIterator<Item = T>>(&mut self, iter: I) {
        for x in iter {
            self.push(x);
        }
    }
}

impl<T> IntoIterator for Few<T> {
    type Item = T;
    type IntoIter = IntoIter<T>;
    fn into_iter(self) -> IntoIter<T> {
        match self.0 {
            Repr::One(x) => IntoIter(Iter::One(Some(x))),
            Repr::Many(v) => IntoIter(Iter::Many(v.into_iter())),
        }
    }
}

impl<'a, T> IntoIterator for &'a Few<T> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl<'a, T> IntoIterator for &'a mut Few<T> {
    type Item = &'a mut T;
    type IntoIter = std::slice::IterMut<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_mut_slice().iter_mut()
    }
}

/// The elements of a [`Few`], by value.
pub struct IntoIter<T>(Iter<T>);

enum Iter<T> {
    One(Option<T>),
    Many(std::vec::IntoIter<T>),
}

impl<T> Iterator for IntoIter<T> {
    type Item = T;
    fn next(&mut self) -> Option<T> {
        match &mut self.0 {
            Iter::One(x) => x.take(),
            Iter::Many(it) => it.next(),
        }
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        match &self.0 {
            Iter::One(x) => (x.is_some() as usize, Some(x.is_some() as usize)),
            Iter::Many(it) => it.size_hint(),
        }
    }
}

impl<T> ExactSizeIterator for IntoIter<T> {}

impl<T> DoubleEndedIterator for IntoIter<T> {
    fn next_back(&mut self) -> Option<T> {
        match &mut self.0 {
            Iter::One(x) => x.take(),
            Iter::Many(it) => it.next_back(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Few;

    #[test]
    fn one_element_is_inline_and_more_are_a_vec() {
        let mut f = Few::new();
        assert!(f.is_empty());
        f.push(1);
        assert!(matches!(f.0, super::Repr::One(1)));
        f.push(2);
        f.push(3);
        assert_eq!(f, vec![1, 2, 3]);
        assert_eq!(format!("{f:?}"), "[1, 2, 3]");
        assert_eq!(f.iter().sum::<i32>(), 6);
        for x in &mut f {
            *x *= 2;
        }
        assert_eq!(f.clone().into_iter().collect::<Vec<_>>(), [2, 4, 6]);
        assert_eq!(Few::from(vec![7]), [7]);
        assert!(matches!(Few::from(vec![7]).0, super::Repr::One(7)));
        let mut v: Few<i32> = (0..5).collect();
        v.clear();
        assert_eq!(v, Vec::<i32>::new());
        let mut g: Few<u8> = Vec::with_capacity(8).into();
        g.push(1);
        g.push(2);
        g.fit();
        assert_eq!(g.into_vec().capacity(), 2);
    }
}
