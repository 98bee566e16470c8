use std::ops::Range;

/// A named part of a file: a glTF primitive (named after its node or mesh, and its material),
/// an OBJ object or group, or the whole of a format that has no parts.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Part {
    pub name: String,
    /// Its input faces, in file order.
    pub faces: Range<usize>,
    /// Drawn see-through (a blended or transmissive glTF material): how try-on assets mark
    /// their lenses.
    pub see_through: bool,
}

/// The index of the part holding each of `faces` (input face indices), or `parts.len()` for a
/// face none holds. `parts`: in file order, not overlapping.
pub fn part_of_faces(parts: &[Part], faces: impl Iterator<Item = usize>) -> Vec<u32> {
    faces.map(|f| parts.partition_point(|p| p.faces.end <= f)).map(|i| i as u32).collect()
}

/// Appends a part named `name` of `count` faces after the faces `parts` already cover.
pub fn push_part(parts: &mut Vec<Part>, name: String, count: usize, see_through: bool) {
    let start = parts.last().map_or(0, |p| p.faces.end);
    if count > 0 {
        parts.push(Part { name, faces: start..start + count, see_through });
    }
}

/// Whether each of `faces` (input face indices) belongs to a see-through part.
pub fn see_through_faces(parts: &[Part], faces: impl Iterator<Item = usize>) -> Vec<bool> {
    part_of_faces(parts, faces).into_iter().map(|i| parts.get(i as usize).is_some_and(|p| p.see_through)).collect()
}
