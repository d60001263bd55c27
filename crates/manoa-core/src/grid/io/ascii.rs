//! ASCII maps: one line per row, **top row first**; `.` (and `G`, `S`, space-free passable
//! letters of Moving AI) free; `#`, `@`, `O`, `T`, `W` blocked.

use crate::error::{Error, Result};
use crate::grid::GridMap;

/// Whether a map character is passable; `None` for a character that is not a map cell.
pub fn passable(c: char) -> Option<bool> {
    match c {
        '.' | 'G' | 'S' => Some(true),
        '#' | '@' | 'O' | 'T' | 'W' => Some(false),
        _ => None,
    }
}

/// Parses rows (top first) into a 1 m/cell map; `source` names the input in errors. `first_line`
/// numbering starts at 1 for the first row given.
pub fn parse_rows<'a>(rows: impl Iterator<Item = &'a str>, source: &str) -> Result<GridMap> {
    parse_rows_at(rows, source, 1)
}

/// As [`parse_rows`], with the 1-based line number of the first row in the file.
pub fn parse_rows_at<'a>(
    rows: impl Iterator<Item = &'a str>,
    source: &str,
    first_line: usize,
) -> Result<GridMap> {
    let max_cells =
        crate::limits::max_cells().map_err(|e| Error::parse(source, None, e.to_string()))?;
    let mut flags: Vec<bool> = Vec::new();
    let mut width: Option<usize> = None;
    let mut height = 0usize;
    for (k, row) in rows.enumerate() {
        let line = first_line + k;
        let row = row.trim_end_matches(['\r', '\n']);
        let mut n = 0usize;
        for (col, c) in row.chars().enumerate() {
            match passable(c) {
                Some(p) => flags.push(!p),
                None => {
                    return Err(Error::parse(
                        source,
                        Some(line),
                        format!(
                            "unexpected character {c:?} in column {} (expected one of . G S # @ O T W)",
                            col + 1
                        ),
                    ));
                }
            }
            n += 1;
            if n > crate::limits::MAX_SIDE_CELLS || flags.len() > max_cells {
                // Stop reading before the flags outgrow the largest map manoa builds.
                let e = crate::limits::check_cells("map size", n, height + 1)
                    .err()
                    .map_or_else(
                        || "map larger than supported".to_string(),
                        |e| e.to_string(),
                    );
                return Err(Error::parse(source, Some(line), e));
            }
        }
        match width {
            None => width = Some(n),
            Some(w) if w != n => {
                return Err(Error::parse(
                    source,
                    Some(line),
                    format!("row has {n} cells, expected {w} like the first row"),
                ));
            }
            _ => {}
        }
        height += 1;
    }
    let width = width.unwrap_or(0);
    if width == 0 || height == 0 {
        return Err(Error::parse(source, None, "the map has no cells"));
    }
    GridMap::from_top_first_flags(width, height, 1.0, &flags)
}

/// Parses a whole ASCII map text (blank lines at the end ignored).
pub fn parse_text(text: &str, source: &str) -> Result<GridMap> {
    let rows: Vec<&str> = text.lines().collect();
    let end = rows
        .iter()
        .rposition(|r| !r.trim().is_empty())
        .map_or(0, |k| k + 1);
    parse_rows(rows[..end].iter().copied(), source)
}

/// The map as ASCII text, top row first, `.` free and `@` blocked, one `\n` after each row.
pub fn to_text(map: &GridMap) -> String {
    let mut s = String::new();
    for row in map.to_ascii_rows() {
        s.push_str(&row);
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ragged_rows_name_the_line() {
        let e = parse_text("...\n..\n", "m.txt").unwrap_err();
        assert_eq!(
            e.to_string(),
            "m.txt:2: row has 2 cells, expected 3 like the first row"
        );
    }

    #[test]
    fn garbage_names_the_character() {
        let e = parse_text("..x\n", "m.txt").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("m.txt:1: unexpected character 'x'"),
            "{e}"
        );
    }

    #[test]
    fn round_trip() {
        let m = parse_text("..@\n@..\n", "m").unwrap();
        assert_eq!(to_text(&m), "..@\n@..\n");
        assert!(m.is_blocked(2, 1) && m.is_blocked(0, 0));
    }
}
