//! Moving AI benchmark maps (`.map`) and scenarios (`.scen`).
//!
//! `.map`: `type octile` / `height H` / `width W` / `map` / H rows of W characters, row 0 of
//! the file being the **top** row. `.` and `G` passable; `@`, `O`, `T` blocked; `S` passable;
//! `W` (water) blocked for ground robots. `.scen`: `version 1`, then tab-separated rows
//! `bucket map width height start_x start_y goal_x goal_y optimal_length`, with x = column and
//! y = row from the top, and the optimum under octile moves without corner cutting.

use crate::error::{Error, Result};
use crate::grid::GridMap;

/// Parses the text of a Moving AI `.map` file; `source` names it in errors.
pub fn parse_map(text: &str, source: &str) -> Result<GridMap> {
    let lines: Vec<&str> = text.lines().collect();
    let mut height: Option<usize> = None;
    let mut width: Option<usize> = None;
    let mut k = 0usize;
    // Header: `type …`, `height H`, `width W` in any order, closed by `map`.
    loop {
        let Some(raw) = lines.get(k) else {
            return Err(Error::parse(
                source,
                Some(k + 1),
                "missing `map` line after the header (type / height / width / map)",
            ));
        };
        let line = raw.trim();
        k += 1;
        if line.is_empty() {
            continue;
        }
        let mut parts = line.split_whitespace();
        let key = parts.next().unwrap_or_default().to_ascii_lowercase();
        let value = parts.next();
        let parse_dim = |v: Option<&str>, what: &str| -> Result<usize> {
            v.and_then(|s| s.parse::<usize>().ok())
                .filter(|&n| n > 0)
                .ok_or_else(|| {
                    Error::parse(
                        source,
                        Some(k),
                        format!(
                            "`{what}` needs a positive whole number, got {:?}",
                            v.unwrap_or("")
                        ),
                    )
                })
        };
        match key.as_str() {
            "type" => {}
            "height" => height = Some(parse_dim(value, "height")?),
            "width" => width = Some(parse_dim(value, "width")?),
            "map" => break,
            _ => {
                return Err(Error::parse(
                    source,
                    Some(k),
                    format!(
                        "malformed header line {line:?} (expected `type`, `height`, `width` or `map`)"
                    ),
                ));
            }
        }
    }
    let h = height.ok_or_else(|| Error::parse(source, Some(k), "header has no `height` line"))?;
    let w = width.ok_or_else(|| Error::parse(source, Some(k), "header has no `width` line"))?;
    crate::limits::check_cells("width × height", w, h)
        .map_err(|e| Error::parse(source, Some(k), e.to_string()))?;
    let rows = &lines[k.min(lines.len())..];
    let rows_end = rows
        .iter()
        .rposition(|r| !r.trim().is_empty())
        .map_or(0, |p| p + 1);
    if rows_end < h {
        return Err(Error::parse(
            source,
            Some(k + rows_end + 1),
            format!("expected {h} map rows after `map`, found {rows_end}"),
        ));
    }
    if rows_end > h {
        return Err(Error::parse(
            source,
            Some(k + h + 1),
            format!("more than the {h} map rows the header declares"),
        ));
    }
    let map = super::ascii::parse_rows_at(rows[..h].iter().copied(), source, k + 1)?;
    if map.width() != w {
        return Err(Error::parse(
            source,
            Some(k + 1),
            format!("rows have {} cells, the header says width {w}", map.width()),
        ));
    }
    Ok(map)
}

/// The map as the text of a Moving AI `.map` file (`.` free, `@` blocked).
pub fn to_map_text(map: &GridMap) -> String {
    let mut s = format!(
        "type octile\nheight {}\nwidth {}\nmap\n",
        map.height(),
        map.width()
    );
    s.push_str(&super::ascii::to_text(map));
    s
}

/// One row of a Moving AI `.scen` file (coordinates as in the file: x = column, y = row from
/// the top).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenRow {
    /// Bucket number.
    pub bucket: u32,
    /// Map file name as written in the row.
    pub map: String,
    /// Map width in cells.
    pub width: usize,
    /// Map height in cells.
    pub height: usize,
    /// Start column.
    pub start_x: usize,
    /// Start row from the top.
    pub start_y: usize,
    /// Goal column.
    pub goal_x: usize,
    /// Goal row from the top.
    pub goal_y: usize,
    /// Optimal octile length without corner cutting, as the file gives it.
    pub optimal_length: f64,
    /// 1-based line of the row in the file.
    pub line: usize,
}

impl ScenRow {
    /// Start as a world point (the cell centre, 1 m cells): `(x + 0.5, H − y − 0.5)`.
    pub fn start_world(&self) -> (f64, f64) {
        (
            self.start_x as f64 + 0.5,
            self.height as f64 - self.start_y as f64 - 0.5,
        )
    }

    /// Goal as a world point (the cell centre, 1 m cells).
    pub fn goal_world(&self) -> (f64, f64) {
        (
            self.goal_x as f64 + 0.5,
            self.height as f64 - self.goal_y as f64 - 0.5,
        )
    }
}

/// Parses the text of a Moving AI `.scen` file.
pub fn parse_scen(text: &str, source: &str) -> Result<Vec<ScenRow>> {
    let mut rows = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let l = raw.trim();
        if l.is_empty() {
            continue;
        }
        if k == 0 && l.to_ascii_lowercase().starts_with("version") {
            continue;
        }
        let f: Vec<&str> = l.split('\t').map(str::trim).collect();
        let f: Vec<&str> = if f.len() == 9 {
            f
        } else {
            l.split_whitespace().collect()
        };
        if f.len() != 9 {
            return Err(Error::parse(
                source,
                Some(line),
                format!("expected 9 tab-separated fields, found {}", f.len()),
            ));
        }
        let int = |s: &str, what: &str| -> Result<usize> {
            s.parse::<usize>().map_err(|_| {
                Error::parse(
                    source,
                    Some(line),
                    format!("{what} must be a whole number ≥ 0, got {s:?}"),
                )
            })
        };
        let opt: f64 = f[8]
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                Error::parse(
                    source,
                    Some(line),
                    format!("optimal length must be a number ≥ 0, got {:?}", f[8]),
                )
            })?;
        let row = ScenRow {
            bucket: int(f[0], "bucket")? as u32,
            map: f[1].to_string(),
            width: int(f[2], "width")?,
            height: int(f[3], "height")?,
            start_x: int(f[4], "start x")?,
            start_y: int(f[5], "start y")?,
            goal_x: int(f[6], "goal x")?,
            goal_y: int(f[7], "goal y")?,
            optimal_length: opt,
            line,
        };
        if row.start_x >= row.width
            || row.goal_x >= row.width
            || row.start_y >= row.height
            || row.goal_y >= row.height
        {
            return Err(Error::parse(
                source,
                Some(line),
                "start or goal outside the declared width × height",
            ));
        }
        rows.push(row);
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_round_trips() {
        let text = "type octile\nheight 2\nwidth 3\nmap\n.@.\nT.G\n";
        let m = parse_map(text, "t.map").unwrap();
        assert_eq!((m.width(), m.height()), (3, 2));
        assert!(m.is_blocked(1, 1) && m.is_blocked(0, 0) && !m.is_blocked(2, 0));
        assert_eq!(parse_map(&to_map_text(&m), "again").unwrap(), m);
    }

    #[test]
    fn errors_name_file_and_line() {
        let e = parse_map("type octile\nheight x\nwidth 3\nmap\n", "t.map").unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.map:2: `height` needs a positive whole number, got \"x\""
        );
        let e = parse_map("type octile\nheight 3\nwidth 3\nmap\n...\n...\n", "t.map").unwrap_err();
        assert!(
            e.to_string().starts_with("t.map:7: expected 3 map rows"),
            "{e}"
        );
        let e = parse_map("type octile\nheight 2\nwidth 3\nmap\n...\n....\n", "t.map").unwrap_err();
        assert!(e.to_string().starts_with("t.map:6: row has 4 cells"), "{e}");
        let e = parse_map("\u{7f}ELF\u{1}\u{2}", "t.map").unwrap_err();
        assert!(
            e.to_string().starts_with("t.map:1: malformed header"),
            "{e}"
        );
    }

    #[test]
    fn scen_rows() {
        let text = "version 1\n0\tm.map\t3\t2\t0\t1\t2\t0\t2.41421356\n";
        let r = parse_scen(text, "s.scen").unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].start_world(), (0.5, 0.5));
        assert_eq!(r[0].goal_world(), (2.5, 1.5));
        assert!(
            parse_scen("version 1\n0\tm.map\t3\n", "s.scen")
                .unwrap_err()
                .to_string()
                .starts_with("s.scen:2:")
        );
    }
}
