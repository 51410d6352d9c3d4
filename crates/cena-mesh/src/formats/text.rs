//! Number formatting for the text formats: shortest round-trip floats (ryu)
//! without a redundant `.0`, and integers through `itoa`, both appended to a
//! byte buffer so no `fmt` machinery runs per number.

/// Appends the shortest text that reads back as exactly `v`.
#[inline]
pub(crate) fn push_f32(out: &mut Vec<u8>, v: f32, buf: &mut ryu::Buffer) {
    let s = buf.format(v).as_bytes();
    // ryu writes integral values as "1.0"; "1" reads back the same.
    let s = s.strip_suffix(b".0").unwrap_or(s);
    out.extend_from_slice(s);
}

#[inline]
pub(crate) fn push_u32(out: &mut Vec<u8>, v: u32, buf: &mut itoa::Buffer) {
    out.extend_from_slice(buf.format(v).as_bytes());
}

/// Formats `items` in parallel blocks and hands each block's bytes to
/// `sink` in order, so output is identical to a serial run but uses every
/// core while memory stays bounded by one round of blocks.
pub(crate) fn format_parallel<T: Sync>(
    items: &[T],
    block: usize,
    format: impl Fn(&[T], &mut Vec<u8>) + Sync,
    mut sink: impl FnMut(&[u8]) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(8);
    if threads == 1 || items.len() <= block {
        let mut buf = Vec::new();
        for chunk in items.chunks(block) {
            buf.clear();
            format(chunk, &mut buf);
            sink(&buf)?;
        }
        return Ok(());
    }
    let mut bufs: Vec<Vec<u8>> = vec![Vec::new(); threads];
    for round in items.chunks(block * threads) {
        std::thread::scope(|s| {
            for (chunk, buf) in round.chunks(block).zip(bufs.iter_mut()) {
                let format = &format;
                s.spawn(move || {
                    buf.clear();
                    format(chunk, buf);
                });
            }
        });
        for buf in bufs.iter().take(round.len().div_ceil(block)) {
            sink(buf)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_are_shortest_and_exact() {
        let mut out = Vec::new();
        let mut b = ryu::Buffer::new();
        for v in [1.0f32, -0.5, 0.1, 1e-7, 3.4028235e38, -0.0] {
            out.clear();
            push_f32(&mut out, v, &mut b);
            let s = std::str::from_utf8(&out).unwrap();
            assert_eq!(s.parse::<f32>().unwrap().to_bits(), v.to_bits(), "{s}");
        }
        out.clear();
        push_f32(&mut out, 2.0, &mut b);
        assert_eq!(out, b"2");
    }

    #[test]
    fn parallel_formatting_keeps_order() {
        let items: Vec<u32> = (0..10_000).collect();
        let mut got = Vec::new();
        format_parallel(
            &items,
            97,
            |c, out| {
                c.iter()
                    .for_each(|v| out.extend_from_slice(format!("{v},").as_bytes()))
            },
            |b| {
                got.extend_from_slice(b);
                Ok(())
            },
        )
        .unwrap();
        let want: String = items.iter().map(|v| format!("{v},")).collect();
        assert_eq!(String::from_utf8(got).unwrap(), want);
    }
}
