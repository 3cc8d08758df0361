//! A user's TOML run configuration merged over each preset and validated (`Config::from_toml`).
#![no_main]

use std::path::Path;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    // The command line reads the file as UTF-8 text first; other bytes never reach the parser.
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    for (preset, _) in neus::config::PRESETS {
        if let Err(e) = neus::config::Config::from_toml(preset, Some(("fuzz.toml", text))) {
            factored_neus_fuzz::assert_names(&e.to_string(), Path::new("fuzz.toml"));
        }
    }
});
