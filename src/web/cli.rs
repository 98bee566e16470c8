use crate::cli::{run, Io};
use js_sys::{Function, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;

/// File access supplied by the JS host (Node): an object with `read(path) → Uint8Array`,
/// `write(path, bytes)`, `listDir(path) → string[]`, `stdout(text)` and `stderr(text)`.
struct JsIo(JsValue);

impl JsIo {
    fn call(&self, name: &str, args: &[JsValue]) -> Result<JsValue, String> {
        let f: Function = Reflect::get(&self.0, &name.into()).map_err(describe)?.dyn_into().map_err(describe)?;
        let array: js_sys::Array = args.iter().collect();
        f.apply(&self.0, &array).map_err(describe)
    }
}

fn describe(e: JsValue) -> String {
    e.dyn_ref::<js_sys::Error>().map(|e| String::from(e.message())).or_else(|| e.as_string()).unwrap_or_else(|| format!("{e:?}"))
}

impl Io for JsIo {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        Ok(Uint8Array::new(&self.call("read", &[path.into()])?).to_vec())
    }
    fn write(&mut self, path: &str, bytes: &[u8]) -> Result<(), String> {
        self.call("write", &[path.into(), Uint8Array::from(bytes).into()]).map(|_| ())
    }
    fn list_dir(&mut self, path: &str) -> Result<Vec<String>, String> {
        let list = self.call("listDir", &[path.into()])?;
        Ok(js_sys::Array::from(&list).iter().filter_map(|v| v.as_string()).collect())
    }
    fn stdout(&mut self, text: &str) {
        let _ = self.call("stdout", &[text.into()]);
    }
    fn stderr(&mut self, text: &str) {
        let _ = self.call("stderr", &[text.into()]);
    }
}

/// Runs the `lunette` command line inside wasm with the host's file access; returns the exit code.
#[wasm_bindgen]
pub fn run_cli(args: Vec<String>, io: JsValue) -> i32 {
    run(&args, &mut JsIo(io))
}
