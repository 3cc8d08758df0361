//! Safetensors checkpoints: `checkpoint::tensor_names`, then `checkpoint::load` into a small fixed model.
#![no_main]

use factored_neus_fuzz::{assert_names, checkpoint_model, put, scratch};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let path = put(scratch(&[]), "checkpoint.safetensors", data);
    if let Err(e) = nn::checkpoint::tensor_names(&path) {
        assert_names(&e.to_string(), &path);
    }
    let (mut params, mut adam) = checkpoint_model();
    if let Err(e) = nn::checkpoint::load(&path, &mut params, &mut adam) {
        assert_names(&e.to_string(), &path);
    }
});
