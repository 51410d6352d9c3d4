//! Reading a big file's root element one child at a time, so that no DOM
//! of the whole file is ever built.
//!
//! A cheap scan ([`outline`]) finds the root element's direct children
//! (skipping comments, CDATA, processing instructions and quoted attribute
//! values); each child is then parsed by roxmltree as a document of its
//! own, read, and dropped. The scan only accepts what it can vouch for:
//! anything unusual at the top level (a DTD, namespaces on the root, text
//! directly in the root, an empty root, junk after it) makes it give up,
//! and the file is read whole as before. Before anything is read, every
//! child and the skeleton around them (prolog, root tag, comments between
//! children, epilog) are parsed once to check they are well-formed
//! ([`Outline::check`]); if any is not, the file is read whole too, so a
//! malformed file gets exactly the error, and the position, that parsing
//! it whole gives. Offsets into a child are offsets into the file plus
//! where the child starts ([`crate::loader::Cx::base`]), so every message
//! names the same `line:col` either way.

use std::borrow::Cow;
use std::cell::Cell;

use rayon::prelude::*;

use crate::error::SceneError;
use crate::loader::{Cx, XNode};
use crate::xml::SourceText;

/// Files shorter than this are parsed whole: a DOM of a small file costs
/// nothing worth avoiding.
const CHUNK_MIN_BYTES: usize = 1 << 20;

thread_local! {
    /// [`CHUNK_MIN_BYTES`], changed by tests that read small files in chunks.
    static MIN_BYTES: Cell<usize> = const { Cell::new(CHUNK_MIN_BYTES) };
}

/// Reads files of at least `n` bytes in chunks on this thread (tests: 0
/// reads every file that way).
#[cfg(test)]
pub(crate) fn set_min_bytes(n: usize) {
    MIN_BYTES.with(|m| m.set(n));
}

/// A root element's children as found by the scan.
pub(crate) struct Outline<'i> {
    text: &'i str,
    /// Prolog, root start tag, the comments and processing instructions
    /// between children, the root's end tag and the epilog: the file
    /// without its children. Its prefix up to the end of the root's start
    /// tag is the file's own, so offsets there are the file's.
    skeleton: String,
    /// Each child element: (start, end, end of its name), byte offsets.
    children: Vec<(u32, u32, u32)>,
    /// XML nodes parsed so far (the skeleton's and each child's read).
    nodes: Cell<usize>,
}

/// Whether `text` is big enough to be worth reading in chunks (and not
/// too big for the outline's offsets).
pub(crate) fn worth_chunking(text: &str) -> bool {
    text.len() >= MIN_BYTES.with(Cell::get) && text.len() < u32::MAX as usize
}

/// Whether a second thread can run beside this one: the machine has more
/// than one core, and threads at all (not in a browser).
pub(crate) fn two_threads() -> bool {
    std::thread::available_parallelism().is_ok_and(|n| n.get() > 1)
}

/// The outline of `text` if it is big enough to be worth reading in
/// chunks and simple enough at its top level to be read that way.
pub(crate) fn outline(text: &str) -> Option<Outline<'_>> {
    if !worth_chunking(text) {
        return None;
    }
    let b = text.as_bytes();
    let mut skeleton = String::new();
    // The prolog: blanks, comments and processing instructions only.
    let mut i = skip_misc(b, 0)?;
    if !starts_name(b, i) {
        return None;
    }
    let root_start = i;
    let root_name_end = name_end(b, i + 1);
    let root_tag_end = tag_end(b, i)?;
    let root_tag = &text[root_start..root_tag_end];
    if root_tag.ends_with("/>") || root_tag.contains("xmlns") {
        return None;
    }
    let root_name = &text[root_start + 1..root_name_end];
    skeleton.push_str(&text[..root_tag_end]);
    i = root_tag_end;
    let mut children = Vec::new();
    loop {
        i = skip_blanks(b, i);
        let rest = &b[i..];
        if rest.starts_with(b"</") {
            let close = &text[i + 2..name_end_at(b, i + 2)];
            if close != root_name {
                return None;
            }
            break;
        }
        if rest.starts_with(b"<!--") || rest.starts_with(b"<?") {
            let end = misc_end(b, i)?;
            skeleton.push_str(&text[i..end]);
            i = end;
            continue;
        }
        if !starts_name(b, i) {
            return None;
        }
        let child_name_end = name_end(b, i + 1);
        if text[i + 1..child_name_end].contains(':') {
            return None;
        }
        let end = element_end(b, i)?;
        children.push((i as u32, end as u32, child_name_end as u32));
        i = end;
    }
    let close = i;
    let end = tag_end(b, close)?;
    if skip_misc(b, end)? != b.len() {
        return None;
    }
    skeleton.push_str(&text[close..]);
    Some(Outline {
        text,
        skeleton,
        children,
        nodes: Cell::new(0),
    })
}

impl<'i> Outline<'i> {
    /// The file without its children, parsed (its root element is the
    /// file's, at the same offsets), or `None` when it is not well-formed
    /// and the file must be read whole.
    pub fn parse_skeleton(&self) -> Option<roxmltree::Document<'_>> {
        let doc =
            roxmltree::Document::parse_with_options(&self.skeleton, crate::xml::options()).ok()?;
        self.nodes.set(doc.descendants().count());
        Some(doc)
    }

    /// Whether the skeleton and every child parse, and the whole stays
    /// under the XML node limit, as parsing the file whole would find.
    /// The children are parsed on the machine's threads.
    fn check(&self) -> bool {
        let Some(outside) = self.parse_skeleton().map(|d| d.descendants().count()) else {
            return false;
        };
        let inside: Option<usize> = self
            .children
            .par_iter()
            .map(|&(s, e, _)| {
                let text = &self.text[s as usize..e as usize];
                roxmltree::Document::parse_with_options(text, crate::xml::options())
                    .ok()
                    .map(|d| d.descendants().count() - 1)
            })
            .sum();
        inside.is_some_and(|n| n + outside <= crate::xml::NODES_LIMIT as usize)
    }

    /// What reading the file in chunks gave, made what reading it whole
    /// gives: when it ended in an error or passed the node limit and the
    /// file is not well-formed after all, the error of parsing it whole
    /// (which reports the first place it goes wrong, wherever that is).
    pub fn finish<T>(
        &self,
        src: &SourceText,
        text: &str,
        read: Result<T, SceneError>,
    ) -> Result<T, SceneError> {
        if read.is_ok() && self.nodes.get() <= crate::xml::NODES_LIMIT as usize {
            return read;
        }
        if self.check() {
            return read;
        }
        let mut spare = String::new();
        match crate::xml::parse_forgiving(src, text, &mut spare, &mut Vec::new()) {
            Err(e) => Err(e),
            Ok(_) => read,
        }
    }
}

/// The root element's children: from one DOM of the whole file, or as
/// chunks of an [`Outline`], each parsed when it is read.
pub(crate) enum Children<'o, 'a, 'i> {
    Dom(Vec<XNode<'a, 'i>>),
    Chunks(&'o Outline<'o>),
}

/// The children of `root`: the outline's when the file is read in chunks
/// (`root` is then the skeleton's), else the DOM's, warning about stray
/// text between them ([`Cx::children`]).
pub(crate) fn children<'o, 'a, 'i>(
    cx: &mut Cx,
    root: XNode<'a, 'i>,
    outline: Option<&'o Outline<'o>>,
) -> Children<'o, 'a, 'i> {
    match outline {
        Some(o) => Children::Chunks(o),
        None => Children::Dom(cx.children(root).collect()),
    }
}

impl Children<'_, '_, '_> {
    pub fn len(&self) -> usize {
        match self {
            Children::Dom(v) => v.len(),
            Children::Chunks(o) => o.children.len(),
        }
    }

    /// The lower-case tag name of child `i` ([`crate::loader::tag`]).
    pub fn tag(&self, i: usize) -> Cow<'_, str> {
        match self {
            Children::Dom(v) => crate::loader::tag(v[i]),
            Children::Chunks(o) => {
                let (s, _, n) = o.children[i];
                let name = &o.text[s as usize + 1..n as usize];
                if name.bytes().any(|b| b.is_ascii_uppercase()) {
                    Cow::Owned(name.to_ascii_lowercase())
                } else {
                    Cow::Borrowed(name)
                }
            }
        }
    }

    /// Runs `f` on every child but the groups and includes, in order, with
    /// its lower-case tag; returns the indices of the groups and includes,
    /// which each dialect reads afterwards with its own `groups_of`.
    pub fn others(
        &self,
        cx: &mut Cx,
        mut f: impl FnMut(&mut Cx, &str, XNode) -> Result<(), SceneError>,
    ) -> Result<Vec<usize>, SceneError> {
        let mut groups = Vec::new();
        for i in 0..self.len() {
            let name = self.tag(i);
            if matches!(&*name, "group" | "input") {
                groups.push(i);
                continue;
            }
            self.with(cx, i, |cx, c| f(cx, &name, c))?;
        }
        Ok(groups)
    }

    /// Runs `f` on child `i`, with `cx`'s offsets set to where the child
    /// is in the file.
    pub fn with(
        &self,
        cx: &mut Cx,
        i: usize,
        f: impl FnOnce(&mut Cx, XNode) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let mut f = Some(f);
        self.each(cx, &[i], |cx, c| f.take().map_or(Ok(()), |f| f(cx, c)))
    }

    /// Runs `f` on each child of `which` (in increasing order), with
    /// `cx`'s offsets set to where the child is in the file. Chunks are
    /// parsed a batch of neighbouring children at a time (as one document
    /// of about [`BATCH_BYTES`], their text wrapped in `<r>…</r>`), so the
    /// cost of starting a parse is shared.
    pub fn each(
        &self,
        cx: &mut Cx,
        which: &[usize],
        mut f: impl FnMut(&mut Cx, XNode) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let o = match self {
            Children::Dom(v) => {
                for &i in which {
                    f(cx, v[i])?;
                }
                return Ok(());
            }
            Children::Chunks(o) => o,
        };
        let span = |i: usize| (o.children[i].0 as usize, o.children[i].1 as usize);
        // The batches, as ranges `k..=last` of `which`.
        let mut batches = Vec::new();
        let mut k = 0;
        while k < which.len() {
            let start = span(which[k]).0;
            let mut last = k;
            while last + 1 < which.len() && span(which[last + 1]).1 - start <= BATCH_BYTES {
                last += 1;
            }
            batches.push((k, last));
            k = last + 1;
        }
        let text_of = |&(k, last): &(usize, usize)| {
            let range = span(which[k]).0..span(which[last]).1;
            let mut text = String::with_capacity(range.len() + WRAP_OPEN.len() + WRAP_CLOSE.len());
            text.push_str(WRAP_OPEN);
            text.push_str(&o.text[range]);
            text.push_str(WRAP_CLOSE);
            text
        };
        fn parse(text: &str) -> Result<roxmltree::Document<'_>, roxmltree::Error> {
            roxmltree::Document::parse_with_options(text, crate::xml::options())
        }
        let two = batches.len() > 1 && two_threads();
        if !two {
            for b in &batches {
                let text = text_of(b);
                o.read_batch(cx, which, *b, &text, parse(&text), &mut f)?;
            }
            return Ok(());
        }
        // On two threads, both parsing: a second thread parses the batches
        // of a wave in order, and this one reads each into nodes as it
        // comes, in the same order; when the batch it needs next is not
        // parsed yet, it parses the next one nobody has taken instead of
        // waiting. Batches are read in order whoever parsed them, so every
        // node, warning and error is what one thread gives.
        for wave in batches.chunks(WAVE) {
            let texts: Vec<String> = wave.iter().map(text_of).collect();
            let shared = Shared::new(texts.len());
            let texts = &texts;
            let shared = &shared;
            let mut result = Ok(());
            std::thread::scope(|s| {
                s.spawn(move || {
                    while let Some(j) = shared.claim() {
                        shared.put(j, parse(&texts[j]));
                    }
                });
                for (k, (b, text)) in wave.iter().zip(texts).enumerate() {
                    let doc = loop {
                        match shared.take_or_claim(k) {
                            Ok(doc) => break doc,
                            Err(j) => shared.put(j, parse(&texts[j])),
                        }
                    };
                    result = o.read_batch(cx, which, *b, text, doc, &mut f);
                    if result.is_err() {
                        break;
                    }
                    shared.read_up_to(k + 1);
                }
                // Stops the second thread when this one stopped early.
                shared.stop();
            });
            result?;
        }
        Ok(())
    }
}

/// A parsed batch, or why it failed.
type Parsed<'t> = Result<roxmltree::Document<'t>, roxmltree::Error>;

/// The batches of one wave between the two threads that parse them:
/// which is taken next, what is parsed and not read yet.
struct Shared<'t> {
    state: std::sync::Mutex<WaveState<'t>>,
    /// Signalled when a batch is parsed, read or the reader stops.
    changed: std::sync::Condvar,
}

struct WaveState<'t> {
    /// The first batch not taken by either thread.
    next: usize,
    /// The first batch not read into nodes yet.
    read: usize,
    /// Parsed batches waiting to be read.
    parsed: Vec<Option<Parsed<'t>>>,
    /// The reader has stopped (an error): parse nothing more.
    stopped: bool,
}

impl<'t> Shared<'t> {
    fn new(n: usize) -> Self {
        Shared {
            state: std::sync::Mutex::new(WaveState {
                next: 0,
                read: 0,
                parsed: (0..n).map(|_| None).collect(),
                stopped: false,
            }),
            changed: std::sync::Condvar::new(),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, WaveState<'t>> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The next batch for the second thread to parse, if any is left;
    /// waits while [`IN_FLIGHT`] batches are taken ahead of the reader.
    fn claim(&self) -> Option<usize> {
        let mut st = self.lock();
        loop {
            if st.stopped || st.next >= st.parsed.len() {
                return None;
            }
            if st.next < st.read + IN_FLIGHT {
                st.next += 1;
                return Some(st.next - 1);
            }
            st = self.changed.wait(st).unwrap_or_else(|e| e.into_inner());
        }
    }

    /// Batch `k` parsed, or else a batch for the caller to parse while
    /// the other thread parses `k`; waits when there is neither.
    fn take_or_claim(&self, k: usize) -> Result<Parsed<'t>, usize> {
        let mut st = self.lock();
        loop {
            if let Some(doc) = st.parsed.get_mut(k).and_then(Option::take) {
                return Ok(doc);
            }
            if !st.stopped && st.next < st.parsed.len() && st.next < st.read + IN_FLIGHT {
                st.next += 1;
                return Err(st.next - 1);
            }
            st = self.changed.wait(st).unwrap_or_else(|e| e.into_inner());
        }
    }

    /// Batch `j`, parsed (dropped when the reader has stopped).
    fn put(&self, j: usize, doc: Parsed<'t>) {
        if let Some(slot) = self.lock().parsed.get_mut(j) {
            *slot = Some(doc);
        }
        self.changed.notify_all();
    }

    /// Batches before `k` are read: more may be parsed ahead.
    fn read_up_to(&self, k: usize) {
        self.lock().read = k;
        self.changed.notify_all();
    }

    /// The reader is done with this wave, or stopped at an error.
    fn stop(&self) {
        let mut st = self.lock();
        st.stopped = true;
        // The documents not read go with the wave's texts.
        st.parsed.clear();
        drop(st);
        self.changed.notify_all();
    }
}

impl Outline<'_> {
    /// Runs `f` on the children `which[k..=last]`, which `text` (the
    /// batch's, wrapped) parsed into `doc`, with `cx`'s offsets set to
    /// where the batch is in the file.
    fn read_batch(
        &self,
        cx: &mut Cx,
        which: &[usize],
        (k, last): (usize, usize),
        text: &str,
        doc: Result<roxmltree::Document, roxmltree::Error>,
        f: &mut impl FnMut(&mut Cx, XNode) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        let first = which[k];
        // The children start after the root's start tag, so at least the
        // wrapper's length into the file.
        let base = self.children[first].0 as usize - WRAP_OPEN.len();
        // Checked by `Outline::check` when it matters; an error here still
        // names its place in the file.
        let doc = doc.map_err(|e| crate::xml::part_error(cx.src, text, base, &e))?;
        self.nodes.set(self.nodes.get() + doc.descendants().count());
        let outer = std::mem::replace(&mut cx.base, base);
        // The batch's elements are the children from `first` on, in order.
        let mut elements = doc.root_element().children().filter(|n| n.is_element());
        let mut at = first;
        let mut result = Ok(());
        for &i in &which[k..=last] {
            // `which` increases, so `i` is never behind `at`.
            let Some(c) = i.checked_sub(at).and_then(|skip| elements.nth(skip)) else {
                break;
            };
            at = i + 1;
            result = f(cx, c);
            if result.is_err() {
                break;
            }
        }
        cx.base = outer;
        result
    }
}

/// How many batches are parsed ahead of the reader at most (enough that
/// the second thread seldom waits while this one reads a run of batches
/// it parsed; each is some hundred kilobytes of DOM), and how many are cut
/// out of the file at a time (about 4 MiB).
const IN_FLIGHT: usize = 12;
/// (Tests: a few, so that a file of some hundred kilobytes takes waves.)
const WAVE: usize = if cfg!(test) { 4 } else { 64 };

/// About how much text one batch of children is parsed in.
const BATCH_BYTES: usize = 64 << 10;
const WRAP_OPEN: &str = "<r>";
const WRAP_CLOSE: &str = "</r>";

/// `b[i]` opens an element: `<` and a character a name may start with.
fn starts_name(b: &[u8], i: usize) -> bool {
    b.get(i) == Some(&b'<')
        && b.get(i + 1)
            .is_some_and(|&c| c.is_ascii_alphabetic() || c == b'_' || c >= 0x80)
}

fn is_blank(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\r' | b'\n')
}

fn skip_blanks(b: &[u8], mut i: usize) -> usize {
    while b.get(i).is_some_and(|&c| is_blank(c)) {
        i += 1;
    }
    i
}

/// Past the name that starts at `i`.
fn name_end(b: &[u8], mut i: usize) -> usize {
    while b
        .get(i)
        .is_some_and(|&c| !is_blank(c) && c != b'/' && c != b'>')
    {
        i += 1;
    }
    i
}

/// Past the name of an end tag that starts at `i`.
fn name_end_at(b: &[u8], i: usize) -> usize {
    name_end(b, i)
}

/// Past blanks, comments and processing instructions from `i`; `None` at
/// anything else that is not an element or the end.
fn skip_misc(b: &[u8], mut i: usize) -> Option<usize> {
    loop {
        i = skip_blanks(b, i);
        if i == b.len() || starts_name(b, i) {
            return Some(i);
        }
        if b[i..].starts_with(b"<!--") || b[i..].starts_with(b"<?") {
            i = misc_end(b, i)?;
        } else {
            return None;
        }
    }
}

/// Past the comment, processing instruction or CDATA section at `i`.
fn misc_end(b: &[u8], i: usize) -> Option<usize> {
    let (skip, close): (usize, &[u8]) = if b[i..].starts_with(b"<!--") {
        (4, b"-->")
    } else if b[i..].starts_with(b"<![CDATA[") {
        (9, b"]]>")
    } else {
        (2, b"?>")
    };
    find(b, i + skip, close).map(|k| k + close.len())
}

fn find(b: &[u8], from: usize, what: &[u8]) -> Option<usize> {
    b.get(from..)?
        .windows(what.len())
        .position(|w| w == what)
        .map(|k| k + from)
}

/// Past the `>` of the tag at `i`, skipping quoted attribute values.
fn tag_end(b: &[u8], mut i: usize) -> Option<usize> {
    while let Some(&c) = b.get(i) {
        match c {
            b'"' | b'\'' => i = b[i + 1..].iter().position(|&q| q == c)? + i + 2,
            b'>' => return Some(i + 1),
            _ => i += 1,
        }
    }
    None
}

/// Past the end of the element that starts at `i`, counting depth. Names
/// are not matched here: a chunk cut wrongly fails to parse on its own.
fn element_end(b: &[u8], mut i: usize) -> Option<usize> {
    let mut depth = 0usize;
    loop {
        let rest = b.get(i..)?;
        if rest.starts_with(b"<!--") || rest.starts_with(b"<?") || rest.starts_with(b"<![CDATA[") {
            i = misc_end(b, i)?;
        } else if rest.starts_with(b"<!") {
            return None;
        } else if rest.starts_with(b"</") {
            i = b[i..].iter().position(|&c| c == b'>')? + i + 1;
            depth = depth.checked_sub(1)?;
            if depth == 0 {
                return Some(i);
            }
        } else {
            let end = tag_end(b, i)?;
            if b[end - 2] != b'/' {
                depth += 1;
            } else if depth == 0 {
                return Some(end);
            }
            i = end;
        }
        // On to the next tag.
        i = b.get(i..)?.iter().position(|&c| c == b'<')? + i;
    }
}

/// The byte range of each child, for tests.
#[cfg(test)]
pub(crate) fn child_ranges(o: &Outline) -> Vec<std::ops::Range<usize>> {
    o.children
        .iter()
        .map(|&(s, e, _)| s as usize..e as usize)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chunks(text: &str) -> Option<Vec<&str>> {
        set_min_bytes(0);
        let o = outline(text)?;
        o.check()
            .then(|| child_ranges(&o).into_iter().map(|r| &text[r]).collect())
    }

    #[test]
    fn children_are_cut_at_their_ends() {
        let text = "<?xml version=\"1.0\"?>\n<!-- c -->\n<world a=\"x>y\">\n  <group n='a>'><x/><!-- </group> --><![CDATA[</group>]]></group>\
                    <?pi </x>?>\n  <b/>\n</world>\n<!-- end -->\n";
        assert_eq!(
            chunks(text).unwrap(),
            [
                "<group n='a>'><x/><!-- </group> --><![CDATA[</group>]]></group>",
                "<b/>"
            ]
        );
    }

    #[test]
    fn what_the_scan_cannot_vouch_for_is_read_whole() {
        for text in [
            "<world>text<a/></world>",
            "<!DOCTYPE world><world><a/></world>",
            "<world xmlns:x=\"u\"><x:a/></world>",
            "<world/>",
            "<world><a/></world>junk",
            "<world><a/></wrld>",
            "<world><a></b></world>",
            "<world><a/><!-- a -- b --></world>",
            "<world><a/>",
        ] {
            assert_eq!(chunks(text), None, "{text}");
        }
    }
}

#[cfg(test)]
#[path = "chunked_tests.rs"]
mod equivalence;
