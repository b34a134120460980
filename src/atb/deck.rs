//! The list-directed ATB deck (`.lin`) as a sequence of records: one record per deck line, its values
//! (quoted strings and numbers, separated by blanks or commas), its 1-based line number, and its card
//! tag when the line carries one (`Card B.2.a`, `Cards F.3.b`: the text after the values that ATB's
//! list-directed reads leave unread).
//!
//! A [`Cursor`] walks the records in deck order as ATB's input routines do: [`Cursor::card`] takes the
//! next record as the named card (checking its tag when it has one), [`Cursor::values`] gathers numbers
//! over as many untagged continuation lines as a list-directed read would (tables: C.5 rows, E.4 points,
//! E.7 rows). Every value read is a field that knows its card, line and position, so an error names
//! the file, the line, the card and the field.

use crate::{Error, Result};

/// One value of a record.
#[derive(Debug, Clone, PartialEq)]
enum Token {
    /// A quoted string, quotes removed.
    Text(String),
    /// Anything else, verbatim (parsed when a number is asked for).
    Bare(String),
}

/// One deck line.
#[derive(Debug, Clone)]
struct DeckLine {
    line: usize,
    tokens: Vec<Token>,
    tag: Option<String>,
}

/// A whole deck, split into records.
#[derive(Debug, Clone)]
pub struct Deck {
    /// File name for errors.
    pub file: String,
    records: Vec<DeckLine>,
}

/// Split one line into values and the trailing card tag.
fn split_line(file: &str, line: usize, text: &str) -> Result<(Vec<Token>, Option<String>)> {
    let mut tokens = Vec::new();
    let mut chars = text.char_indices().peekable();
    while let Some(&(i, c)) = chars.peek() {
        if c.is_whitespace() || c == ',' {
            chars.next();
            continue;
        }
        if c == '"' || c == '\'' {
            chars.next();
            let mut s = String::new();
            let mut closed = false;
            for (_, d) in chars.by_ref() {
                if d == c {
                    closed = true;
                    break;
                }
                s.push(d);
            }
            if !closed {
                return Err(Error::input_at(
                    file,
                    line,
                    format!("unterminated string starting at column {}", i + 1),
                ));
            }
            tokens.push(Token::Text(s));
            continue;
        }
        let rest = &text[i..];
        let lower = rest.to_ascii_lowercase();
        if lower.starts_with("card") {
            let tag = rest.split_whitespace().nth(1).unwrap_or("").to_string();
            return Ok((tokens, Some(tag)));
        }
        let mut s = String::new();
        while let Some(&(_, d)) = chars.peek() {
            if d.is_whitespace() || d == ',' {
                break;
            }
            s.push(d);
            chars.next();
        }
        tokens.push(Token::Bare(s));
    }
    Ok((tokens, None))
}

impl Deck {
    /// Split `text` (the contents of `file`) into records; blank lines are kept as empty records.
    pub fn parse(file: &str, text: &str) -> Result<Deck> {
        let records = text
            .lines()
            .enumerate()
            .map(|(i, l)| {
                split_line(file, i + 1, l).map(|(tokens, tag)| DeckLine { line: i + 1, tokens, tag })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Deck { file: file.to_string(), records })
    }

    /// Read and split the deck at `path`.
    pub fn read(path: &std::path::Path) -> Result<Deck> {
        let text = crate::io::input::read_text(path)?;
        Deck::parse(&path.display().to_string(), &text)
    }

    /// A cursor at the deck's first record.
    pub fn cursor(&self) -> Cursor<'_> {
        Cursor { deck: self, next: 0 }
    }
}

/// A position in a deck.
#[derive(Debug, Clone)]
pub struct Cursor<'a> {
    deck: &'a Deck,
    next: usize,
}

/// The values of one card as read: where it is and what it holds.
#[derive(Debug, Clone)]
pub struct Card<'a> {
    file: &'a str,
    /// The card name asked for (`B.2.a`).
    pub card: String,
    /// 1-based deck line of the card's first value.
    pub line: usize,
    /// Last deck line the card's values came from.
    pub last_line: usize,
    values: Vec<(usize, Token)>,
}

/// How an error names fields `fields` (0-based) of card `card`: `card B.2.a field 2 (weight): msg`,
/// `card B.2.a fields 3-5 (Ixx, Iyy, Izz): msg`.
pub fn field_message(
    card: &str,
    fields: std::ops::Range<usize>,
    what: &str,
    msg: impl std::fmt::Display,
) -> String {
    let numbers = if fields.len() > 1 {
        format!("fields {}-{}", fields.start + 1, fields.end)
    } else {
        format!("field {}", fields.start + 1)
    };
    format!("card {card} {numbers} ({what}): {msg}")
}

/// Tags as the decks write them: `B.2.a`, `b.2.A`, `A.1b` all name the same card as `A.1.b`.
fn same_card(tag: &str, want: &str) -> bool {
    let norm = |s: &str| s.chars().filter(|c| *c != '.').collect::<String>().to_ascii_lowercase();
    let (t, w) = (norm(tag), norm(want));
    t == w || (w.len() < t.len() && t.starts_with(&w))
}

impl<'a> Cursor<'a> {
    /// The deck's file name.
    pub fn file(&self) -> &'a str {
        &self.deck.file
    }

    /// The line of the next record (or one past the end).
    pub fn line(&self) -> usize {
        self.deck.records.get(self.next).map(|r| r.line).unwrap_or(self.deck.records.len() + 1)
    }

    /// Whether every record has been read.
    pub fn at_end(&self) -> bool {
        self.deck.records[self.next..].iter().all(|r| r.tokens.is_empty() && r.tag.is_none())
    }

    /// Skip blank lines.
    fn skip_blank(&mut self) {
        while self.deck.records.get(self.next).is_some_and(|r| r.tokens.is_empty() && r.tag.is_none()) {
            self.next += 1;
        }
    }

    /// The tag of the next record, if it has one.
    pub fn peek_tag(&mut self) -> Option<&'a str> {
        self.skip_blank();
        self.deck.records.get(self.next).and_then(|r| r.tag.as_deref())
    }

    /// Take the next record as card `name`: an error if the deck has ended or the record is tagged
    /// as another card.
    pub fn card(&mut self, name: &str) -> Result<Card<'a>> {
        self.skip_blank();
        let Some(r) = self.deck.records.get(self.next) else {
            return Err(Error::input_at(
                self.file(),
                self.line(),
                format!("card {name} expected, the deck ends"),
            ));
        };
        if let Some(tag) = &r.tag {
            if !same_card(tag, name) {
                return Err(Error::input_at(
                    self.file(),
                    r.line,
                    format!("card {name} expected, found card {tag}"),
                ));
            }
        }
        self.next += 1;
        Ok(Card {
            file: self.file(),
            card: name.to_string(),
            line: r.line,
            last_line: r.line,
            values: r.tokens.iter().map(|t| (r.line, t.clone())).collect(),
        })
    }

    /// Gather `n` values of card `name` from the next records, a list-directed read: values are taken
    /// line after line until `n` are read; the rest of the last line is left unread.
    pub fn values(&mut self, name: &str, n: usize) -> Result<Card<'a>> {
        let mut c = self.card(name)?;
        while c.values.len() < n {
            self.skip_blank();
            let Some(r) = self.deck.records.get(self.next) else {
                return Err(Error::input_at(
                    self.file(),
                    c.line,
                    format!("card {name}: {n} values expected, the deck ends after {}", c.values.len()),
                ));
            };
            if r.tag.is_some() && !r.tag.as_deref().is_some_and(|t| same_card(t, name)) {
                return Err(Error::input_at(
                    self.file(),
                    r.line,
                    format!(
                        "card {name}: {n} values expected, {} found before card {}",
                        c.values.len(),
                        r.tag.as_deref().unwrap_or("")
                    ),
                ));
            }
            c.values.extend(r.tokens.iter().map(|t| (r.line, t.clone())));
            c.last_line = r.line;
            self.next += 1;
        }
        c.values.truncate(n);
        Ok(c)
    }
}

impl Card<'_> {
    /// Number of values on the card.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether the card holds no value.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The deck file.
    pub fn file(&self) -> &str {
        self.file
    }

    /// Each value's deck line and its text as written (a string in double quotes).
    pub fn written(&self) -> Vec<(usize, String)> {
        let text = |t: &Token| match t {
            Token::Text(s) => format!("\"{s}\""),
            Token::Bare(s) => s.clone(),
        };
        self.values.iter().map(|(l, t)| (*l, text(t))).collect()
    }

    /// An input error about field `i` (1-based in the message) named `what`.
    pub fn error(&self, i: usize, what: &str, msg: impl std::fmt::Display) -> Error {
        let line = self.values.get(i).map(|(l, _)| *l).unwrap_or(self.line);
        Error::input_at(self.file, line, field_message(&self.card, i..i + 1, what, msg))
    }

    /// An input error about the card as a whole.
    pub fn card_error(&self, msg: impl std::fmt::Display) -> Error {
        Error::input_at(self.file, self.line, format!("card {}: {msg}", self.card))
    }

    fn token(&self, i: usize, what: &str) -> Result<&Token> {
        self.values.get(i).map(|(_, t)| t).ok_or_else(|| {
            self.error(i, what, format!("missing (the card has {} values)", self.values.len()))
        })
    }

    /// Field `i` (0-based) as a number.
    pub fn f64(&self, i: usize, what: &str) -> Result<f64> {
        match self.token(i, what)? {
            Token::Bare(s) => {
                let x: f64 = s
                    .replace(['d', 'D'], "e")
                    .parse()
                    .map_err(|_| self.error(i, what, format!("`{s}` is not a number")))?;
                if x.is_finite() {
                    Ok(x)
                } else {
                    Err(self.error(i, what, format!("`{s}` is not finite")))
                }
            }
            Token::Text(s) => {
                Err(self.error(i, what, format!("a number expected, found the string \"{s}\"")))
            }
        }
    }

    /// Field `i` as a whole number (ATB integers; a real with no fraction is accepted).
    pub fn int(&self, i: usize, what: &str) -> Result<i64> {
        let x = self.f64(i, what)?;
        if x.fract() == 0.0 && x.abs() < 1e15 {
            Ok(x as i64)
        } else {
            Err(self.error(i, what, format!("{x} is not a whole number")))
        }
    }

    /// Fields `i..i+3` as a 3-vector.
    pub fn v3(&self, i: usize, what: &str) -> Result<[f64; 3]> {
        Ok([self.f64(i, what)?, self.f64(i + 1, what)?, self.f64(i + 2, what)?])
    }

    /// Fields `i..i+n` as numbers.
    pub fn f64s(&self, i: usize, n: usize, what: &str) -> Result<Vec<f64>> {
        (i..i + n).map(|k| self.f64(k, what)).collect()
    }

    /// Field `i` as a string (quoted in the deck).
    pub fn text(&self, i: usize, what: &str) -> Result<String> {
        match self.token(i, what)? {
            Token::Text(s) => Ok(s.clone()),
            Token::Bare(s) => Err(self.error(i, what, format!("a quoted string expected, found `{s}`"))),
        }
    }

    /// Refuse a non-zero field: egress does not model what it selects.
    pub fn zero(&self, i: usize, what: &str, why: &str) -> Result<()> {
        let x = self.f64(i, what)?;
        if x == 0.0 {
            Ok(())
        } else {
            Err(self.error(i, what, format!("{x} is not supported: {why}")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_values_strings_and_tags() {
        let d =
            Deck::parse("d.lin", " \"LT\"  34.77, 1.6  Card B.2.a\r\n 1 2\n 3 4 5 6\n\"A B\" Card A.1b\n")
                .unwrap();
        let mut c = d.cursor();
        let b = c.card("B.2.a").unwrap();
        assert_eq!(b.text(0, "name").unwrap(), "LT");
        assert_eq!(b.f64(2, "Ixx").unwrap(), 1.6);
        let t = c.values("E.4.b", 5).unwrap();
        assert_eq!((t.line, t.last_line, t.len()), (2, 3, 5));
        assert_eq!(t.f64(4, "y").unwrap(), 5.0);
        assert_eq!(c.card("A.1.b").unwrap().text(0, "title").unwrap(), "A B");
        assert!(c.at_end());
    }

    #[test]
    fn errors_name_line_card_and_field() {
        let d = Deck::parse("d.lin", "1 2 Card A.4\n1 x Card A.5\n").unwrap();
        let mut c = d.cursor();
        let e = c.card("B.1").unwrap_err().to_string();
        assert!(e.contains("d.lin:1") && e.contains("card B.1 expected, found card A.4"), "{e}");
        c.card("A.4").unwrap();
        let a5 = c.card("A.5").unwrap();
        let e = a5.f64(1, "flag").unwrap_err().to_string();
        assert_eq!(e, "d.lin:2: card A.5 field 2 (flag): `x` is not a number");
        let e = a5.f64(5, "flag").unwrap_err().to_string();
        assert!(e.contains("missing"), "{e}");
    }
}
