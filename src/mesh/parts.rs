use std::ops::Range;

/// A named part of a file: a glTF primitive (named after its node or mesh, and its material),
/// an OBJ object or group, or the whole of a format that has no parts.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Part {
    pub name: String,
    /// Its input faces, in file order.
    pub faces: Range<usize>,
}

/// The index of the part holding each of `faces` (input face indices), or `parts.len()` for a
/// face none holds. `parts`: in file order, not overlapping.
pub fn part_of_faces(parts: &[Part], faces: impl Iterator<Item = usize>) -> Vec<u32> {
    faces.map(|f| parts.partition_point(|p| p.faces.end <= f)).map(|i| i as u32).collect()
}

/// Appends a part named `name` of `count` faces after the faces `parts` already cover.
pub fn push_part(parts: &mut Vec<Part>, name: String, count: usize) {
    let start = parts.last().map_or(0, |p| p.faces.end);
    if count > 0 {
        parts.push(Part { name, faces: start..start + count });
    }
}
