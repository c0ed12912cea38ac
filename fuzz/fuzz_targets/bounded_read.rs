#![no_main]
//! Streams of any length and content read under a size bound, and the
//! exported-run counts taken from any text: each ends, none panics, and a
//! stream over the bound is refused (issue 20: special files, long lines).

use hydro::input::file_access::{SizeLimit, read_stream};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    // Repeat the input so that short inputs reach past the 4 MiB bound too.
    let times = 1 + data.first().map_or(0, |&b| b as usize) * 1000;
    let stream = std::io::Read::take(
        std::io::repeat(data.get(1).copied().unwrap_or(b'x')),
        (data.len() * times) as u64,
    );
    if let Ok(bytes) = read_stream(Path::new("fuzz"), stream, SizeLimit::Document) {
        assert!(bytes.len() as u64 <= SizeLimit::Document.bytes());
    }
    let text = String::from_utf8_lossy(data);
    let (rows, periods) = hydro::input::hydrodynamic::wamit::row_and_period_counts(&text);
    assert!(periods <= rows);
});
