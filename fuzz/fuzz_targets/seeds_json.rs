#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::segment::Seeds;

fuzz_target!(|data: &[u8]| {
    if let Ok(seeds) = Seeds::from_json(&String::from_utf8_lossy(data)) {
        let clean: Vec<Option<u32>> = (0..64).map(|i| (i % 5 != 0).then_some(i)).collect();
        let _ = seeds.resolve(&clean);
        let _ = Seeds::from_json(&seeds.to_json());
    }
});
