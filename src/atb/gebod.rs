//! GEBOD body files (`.ain`): ATB's cards B.1-B.6 in fixed columns, each record tagged `CARD B.n`
//! from column 73 (continuation lines untagged). Columns (1-based):
//! - B.1: segments (1-6), joints (7-12), body name (13-72);
//! - B.2 line 1: name (1-4), plot symbol (6), weight, Ixx, Iyy, Izz, ellipsoid semi-axes x y z,
//!   centre x y z (ten 6-column fields from 7), define-rotation flag (67-72); line 2 (when the flag
//!   is set): principal-axis yaw, pitch, roll (three 6-column fields from 13);
//! - B.3 line 1: name (1-4), plot symbol (6), Seg JNT (7-10), joint type (11-14), location in the
//!   parent x y z, in the child x y z (six 6-column fields from 15); line 2: joint-axis Z, Y, X
//!   rotations in the parent, then in the child (six 6-column fields from 15), then three flags
//!   that must be 0;
//! - B.4: flexure linear, quadratic, cubic, energy dissipation (four 6-column fields), stop (12
//!   columns), torsion the same;
//! - B.5: viscous, Coulomb, Coulomb full-friction angular velocity (6 columns each; blank = 0);
//! - B.6: integration tests (not read).

use crate::atb::body::{Body, JointCards, SegmentCards};
use crate::{Error, Result};

/// One fixed-column line.
struct FixedLine<'a> {
    file: &'a str,
    /// 1-based line number.
    number: usize,
    text: &'a str,
    card: &'static str,
}

impl FixedLine<'_> {
    fn err(&self, from: usize, to: usize, what: &str, msg: impl std::fmt::Display) -> Error {
        Error::input_at(
            self.file,
            self.number,
            format!("card {} columns {}-{} ({what}): {msg}", self.card, from + 1, to),
        )
    }

    /// Columns `from..to` (0-based, end exclusive), trimmed.
    fn cols(&self, from: usize, to: usize) -> &str {
        let end = to.min(self.text.len());
        if from >= end {
            ""
        } else {
            self.text.get(from..end).unwrap_or("").trim()
        }
    }

    /// A real in columns `from..to`; blank is 0.
    fn real(&self, from: usize, to: usize, what: &str) -> Result<f64> {
        let s = self.cols(from, to);
        if s.is_empty() {
            return Ok(0.0);
        }
        let x: f64 = s.parse().map_err(|_| self.err(from, to, what, format!("`{s}` is not a number")))?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.err(from, to, what, format!("`{s}` is not finite")))
        }
    }

    /// `n` reals of `width` columns from column `from`.
    fn reals<const N: usize>(&self, from: usize, width: usize, what: &str) -> Result<[f64; N]> {
        let mut out = [0.0; N];
        for (k, x) in out.iter_mut().enumerate() {
            *x = self.real(from + k * width, from + (k + 1) * width, what)?;
        }
        Ok(out)
    }

    fn int(&self, from: usize, to: usize, what: &str) -> Result<i64> {
        let s = self.cols(from, to);
        if s.is_empty() {
            return Ok(0);
        }
        s.parse().map_err(|_| self.err(from, to, what, format!("`{s}` is not a whole number")))
    }
}

/// The file's lines, with a check of each record's tag.
struct Lines<'a> {
    file: &'a str,
    lines: Vec<&'a str>,
    next: usize,
}

impl<'a> Lines<'a> {
    /// The next line as card `card`; `tagged`: it must carry the card's tag.
    fn take(&mut self, card: &'static str, tagged: bool) -> Result<FixedLine<'a>> {
        let Some(text) = self.lines.get(self.next) else {
            return Err(Error::input_at(
                self.file,
                self.next + 1,
                format!("card {card} expected, the file ends"),
            ));
        };
        self.next += 1;
        let line = FixedLine { file: self.file, number: self.next, text, card };
        let tag = text.to_ascii_uppercase().find("CARD").map(|i| text[i + 4..].trim().to_ascii_uppercase());
        match (&tag, tagged) {
            (Some(t), true) if t == card => Ok(line),
            (None, false) => Ok(line),
            (Some(t), _) => {
                Err(Error::input_at(self.file, self.next, format!("card {card} expected, found card {t}")))
            }
            (None, true) => Err(Error::input_at(
                self.file,
                self.next,
                format!("card {card} expected, found an untagged line"),
            )),
        }
    }
}

/// Read a GEBOD body from the text of `file`.
pub fn parse(file: &str, text: &str) -> Result<Body> {
    let mut l = Lines { file, lines: text.lines().collect(), next: 0 };
    let b1 = l.take("B.1", true)?;
    let nseg =
        usize::try_from(b1.int(0, 6, "segments")?).map_err(|_| b1.err(0, 6, "segments", "must be >= 0"))?;
    let njnt =
        usize::try_from(b1.int(6, 12, "joints")?).map_err(|_| b1.err(6, 12, "joints", "must be >= 0"))?;
    let tag = b1.text.to_ascii_uppercase().find("CARD").unwrap_or(b1.text.len());
    let mut body = Body {
        file: file.to_string(),
        name: b1.text.get(12.min(tag)..tag).unwrap_or("").trim().to_string(),
        segments: Vec::new(),
        joints: Vec::new(),
    };
    for _ in 0..nseg {
        let a = l.take("B.2", true)?;
        let v: [f64; 10] = a.reals(6, 6, "mass properties and ellipsoid")?;
        let axes_ypr = if a.int(66, 72, "define rotation")? != 0 {
            l.take("B.2", false)?.reals(12, 6, "principal yaw, pitch, roll")?
        } else {
            [0.0; 3]
        };
        body.segments.push(SegmentCards {
            line: a.number,
            name: a.cols(0, 4).to_string(),
            weight_lb: v[0],
            moments: [v[1], v[2], v[3]],
            semi_axes: [v[4], v[5], v[6]],
            centre: [v[7], v[8], v[9]],
            axes_ypr,
        });
    }
    for _ in 0..njnt {
        let a = l.take("B.3", true)?;
        let loc: [f64; 6] = a.reals(14, 6, "joint locations")?;
        let b = l.take("B.3", false)?;
        let rot: [f64; 6] = b.reals(14, 6, "joint-axis rotations")?;
        let flags = b.cols(50, b.text.len());
        if flags.split_whitespace().any(|f| f != "0") {
            return Err(b.err(
                50,
                b.text.len(),
                "flags",
                format!("`{flags}`: non-zero flags are not supported (egress does not model them)"),
            ));
        }
        let parent = a.int(6, 10, "Seg JNT")?;
        body.joints.push(JointCards {
            line: a.number,
            name: a.cols(0, 4).to_string(),
            parent: usize::try_from(parent).map_err(|_| a.err(6, 10, "Seg JNT", "must be >= 0"))?,
            kind: a.int(10, 14, "joint type")?,
            in_parent: [loc[0], loc[1], loc[2]],
            in_child: [loc[3], loc[4], loc[5]],
            parent_ypr: [rot[0], rot[1], rot[2]],
            child_ypr: [rot[3], rot[4], rot[5]],
            spring: [0.0; 10],
            spring_line: 0,
            viscous: [0.0; 3],
        });
    }
    for j in 0..njnt {
        let c = l.take("B.4", true)?;
        let f: [f64; 4] = c.reals(0, 6, "flexure")?;
        let t: [f64; 4] = c.reals(36, 6, "torsion")?;
        let (fs, ts) = (c.real(24, 36, "flexure stop")?, c.real(60, 72, "torsion stop")?);
        body.joints[j].spring = [f[0], f[1], f[2], f[3], fs, t[0], t[1], t[2], t[3], ts];
        body.joints[j].spring_line = c.number;
    }
    for j in 0..njnt {
        body.joints[j].viscous =
            l.take("B.5", true)?.reals(0, 6, "viscous, Coulomb, Coulomb angular velocity")?;
    }
    for _ in 0..nseg {
        l.take("B.6", true)?;
    }
    if let Some(extra) = l.lines[l.next..].iter().position(|s| !s.trim().is_empty()) {
        return Err(Error::input_at(file, l.next + extra + 1, "text after the last card B.6"));
    }
    Ok(body)
}

/// Read the GEBOD body file at `path`.
pub fn read(path: &std::path::Path) -> Result<Body> {
    let text = crate::io::input::read_text(path)?;
    parse(&path.display().to_string(), &text)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO: &str = "     2     1        TWO SEGMENTS                                        CARD B.1\n LT  1 24.870.92020.84511.0672 4.718 6.942 4.322-0.472 0.000 0.885   1  CARD B.2\n              0.00 14.40   0.0\n CT  2  5.100.14480.08090.2189 4.389 6.092 3.341-1.463 0.000 0.105   0  CARD B.2\n  P  M   1   0 -1.45  0.00 -2.24 -2.39  0.00  2.25                      CARD B.3\n                0.00  0.00  0.00  0.00  5.00  0.00                         0 0 0\n  0.00 10.00  0.00  0.70       20.00  0.00 10.00  0.00  0.70        5.00CARD B.4\n 0.100         30.                                                      CARD B.5\n  0.01  0.01  0.01  0.01  0.01  0.01  0.10  0.10  0.10  0.10  0.10  0.01CARD B.6\n  0.01  0.01  0.01  0.00  0.00  0.00  0.10  0.10  0.10  0.00  0.00  0.00CARD B.6\n";

    #[test]
    fn reads_the_fixed_columns() {
        let b = parse("two.ain", TWO).unwrap();
        assert_eq!(b.name, "TWO SEGMENTS");
        assert_eq!(
            (b.segments[0].name.as_str(), b.segments[0].weight_lb, b.segments[0].moments),
            ("LT", 24.87, [0.9202, 0.8451, 1.0672])
        );
        assert_eq!((b.segments[0].centre, b.segments[0].axes_ypr), ([-0.472, 0.0, 0.885], [0.0, 14.4, 0.0]));
        assert_eq!(b.segments[1].axes_ypr, [0.0; 3], "flag 0: no second line");
        let j = &b.joints[0];
        assert_eq!(
            (j.parent, j.kind, j.in_parent, j.in_child, j.child_ypr),
            (1, 0, [-1.45, 0.0, -2.24], [-2.39, 0.0, 2.25], [0.0, 5.0, 0.0])
        );
        assert_eq!(j.spring, [0.0, 10.0, 0.0, 0.7, 20.0, 0.0, 10.0, 0.0, 0.7, 5.0]);
        assert_eq!(j.viscous, [0.1, 0.0, 30.0], "blank Coulomb is 0");
    }

    #[test]
    fn errors_name_line_card_and_columns() {
        let bad = TWO.replacen("24.87", "24.8x", 1);
        let e = parse("two.ain", &bad).unwrap_err().to_string();
        assert_eq!(
            e,
            "two.ain:2: card B.2 columns 7-12 (mass properties and ellipsoid): `24.8x` is not a number"
        );
        let e = parse("two.ain", &TWO.replacen("CARD B.4", "CARD B.5", 1)).unwrap_err().to_string();
        assert!(e.contains("two.ain:7") && e.contains("card B.4 expected, found card B.5"), "{e}");
        let e = parse(
            "two.ain",
            &TWO.replacen("                         0 0 0", "                         0 1 0", 1),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("two.ain:6") && e.contains("flags"), "{e}");
    }
}
