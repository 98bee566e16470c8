/// The other files a `.gltf` may refer to: those beside it on disk, or dropped with it.
pub trait ExternalFiles {
    /// The contents of the file called `name`, if there is one.
    fn get(&self, name: &str) -> Option<Vec<u8>>;
    /// The names of every file on offer (for finding a buffer whose file was renamed).
    fn names(&self) -> Vec<String>;
}

/// No other files: for formats and tests that need none.
pub struct NoFiles;

impl ExternalFiles for NoFiles {
    fn get(&self, _: &str) -> Option<Vec<u8>> {
        None
    }
    fn names(&self) -> Vec<String> {
        Vec::new()
    }
}

/// Files held in memory by name, as a drag-and-drop delivers them.
pub struct FileMap(pub Vec<(String, Vec<u8>)>);

impl ExternalFiles for FileMap {
    fn get(&self, name: &str) -> Option<Vec<u8>> {
        let base = name.rsplit('/').next().unwrap_or(name);
        self.0.iter().find(|(n, _)| n == name || n == base).map(|(_, b)| b.clone())
    }
    fn names(&self) -> Vec<String> {
        self.0.iter().map(|(n, _)| n.clone()).collect()
    }
}
