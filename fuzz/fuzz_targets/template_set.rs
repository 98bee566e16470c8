#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::transfer::TemplateSet;

// A template set file as "Import library" or `apply --model` reads it, each template opened.
fuzz_target!(|data: &[u8]| {
    if let Ok(set) = TemplateSet::from_zip(data) {
        for i in 0..set.templates.len() {
            let _ = set.load(i);
        }
    }
});
