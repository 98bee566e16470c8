#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::learn::TrainedModel;

fuzz_target!(|data: &[u8]| {
    let _ = TrainedModel::from_json(&String::from_utf8_lossy(data));
});
