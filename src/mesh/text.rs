//! Whitespace-separated tokens with line numbers, shared by the text formats.

use super::MeshError;

pub struct Tokens<'a> {
    format: &'static str,
    text: &'a str,
    pos: usize,
    line: usize,
    comment: Option<char>,
}

impl<'a> Tokens<'a> {
    pub fn new(format: &'static str, bytes: &'a [u8], comment: Option<char>) -> Result<Self, MeshError> {
        let text = std::str::from_utf8(bytes)
            .map_err(|e| MeshError::header(format, format!("not text: {e}")))?;
        Ok(Tokens { format, text, pos: 0, line: 1, comment })
    }


    pub fn remaining_bytes(&self) -> usize {
        self.text.len() - self.pos
    }

    /// The next token, or `None` at the end of the text.
    pub fn next_token(&mut self) -> Option<&'a str> {
        let bytes = self.text.as_bytes();
        loop {
            while self.pos < bytes.len() && bytes[self.pos].is_ascii_whitespace() {
                if bytes[self.pos] == b'\n' {
                    self.line += 1;
                }
                self.pos += 1;
            }
            if self.pos >= bytes.len() {
                return None;
            }
            if self.comment.is_some_and(|c| bytes[self.pos] == c as u8) {
                while self.pos < bytes.len() && bytes[self.pos] != b'\n' {
                    self.pos += 1;
                }
                continue;
            }
            let start = self.pos;
            while self.pos < bytes.len() && !bytes[self.pos].is_ascii_whitespace() {
                self.pos += 1;
            }
            return Some(&self.text[start..self.pos]);
        }
    }

    /// The rest of the current line (for line-oriented headers), trimmed.
    pub fn rest_of_line(&mut self) -> &'a str {
        let bytes = self.text.as_bytes();
        let start = self.pos;
        while self.pos < bytes.len() && bytes[self.pos] != b'\n' {
            self.pos += 1;
        }
        self.text[start..self.pos].trim()
    }

    pub fn expect_token(&mut self, what: &str) -> Result<&'a str, MeshError> {
        self.next_token()
            .ok_or_else(|| MeshError::truncated(self.format, format!("expected {what} at line {}", self.line)))
    }

    pub fn number<T: std::str::FromStr>(&mut self, what: &str) -> Result<T, MeshError> {
        let token = self.expect_token(what)?;
        token
            .parse::<T>()
            .map_err(|_| MeshError::parse(self.format, self.line, format!("expected {what}, found '{token}'")))
    }

    pub fn error(&self, detail: impl Into<String>) -> MeshError {
        MeshError::parse(self.format, self.line, detail)
    }
}

/// Splits a polygon of `n` corner indices into a fan of triangles.
pub fn fan(corners: &[u32], out: &mut Vec<[u32; 3]>) {
    for i in 1..corners.len().saturating_sub(1) {
        out.push([corners[0], corners[i], corners[i + 1]]);
    }
}
