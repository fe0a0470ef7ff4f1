//! Reading TOML input files with errors that name the file, the line and column, and the field.
//!
//! Design choice: serde does the structural work (types, missing and unknown keys) and this module
//! only names things. When serde fails, the byte span it reports is mapped back onto the
//! document's own spanned syntax tree (`toml::de::DeTable`) to recover the dotted field path
//! (`obstacles[2].radius`), so no hand-written walker duplicates the deserializer. Semantic checks
//! that come after deserialization point at values kept as [`toml::Spanned`].

use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// A 1-based line and column (columns count characters, not bytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Location {
    /// Line number, from 1.
    pub line: usize,
    /// Column number, from 1.
    pub column: usize,
}

/// One problem found in an input file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Where in the file, when known.
    pub location: Option<Location>,
    /// The dotted field path (`obstacles[2].radius`), when known.
    pub field: Option<String>,
    /// What is wrong, in words a user understands.
    pub message: String,
}

/// Why an input file could not be loaded.
#[derive(Debug)]
#[non_exhaustive]
pub enum LoadErrorKind {
    /// The file could not be read.
    Io(std::io::Error),
    /// The file was read but is not acceptable; one diagnostic per problem found.
    Invalid(Vec<Diagnostic>),
}

/// An input file that could not be loaded, with every problem found in it.
#[derive(Debug)]
pub struct LoadError {
    /// The file, as the user named it.
    pub path: PathBuf,
    /// What went wrong.
    pub kind: LoadErrorKind,
}

impl LoadError {
    /// The diagnostics, empty for an I/O error.
    pub fn diagnostics(&self) -> &[Diagnostic] {
        match &self.kind {
            LoadErrorKind::Invalid(d) => d,
            LoadErrorKind::Io(_) => &[],
        }
    }
}

impl fmt::Display for LoadError {
    /// One line per problem: `path:line:column: field `name`: message`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = self.path.display();
        match &self.kind {
            LoadErrorKind::Io(e) => write!(f, "{path}: cannot read the file: {e}"),
            LoadErrorKind::Invalid(diagnostics) => {
                for (i, d) in diagnostics.iter().enumerate() {
                    if i > 0 {
                        writeln!(f)?;
                    }
                    write!(f, "{path}")?;
                    if let Some(loc) = d.location {
                        write!(f, ":{}:{}", loc.line, loc.column)?;
                    }
                    write!(f, ": ")?;
                    if let Some(field) = &d.field {
                        write!(f, "field `{field}`: ")?;
                    }
                    write!(f, "{}", d.message)?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for LoadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.kind {
            LoadErrorKind::Io(e) => Some(e),
            LoadErrorKind::Invalid(_) => None,
        }
    }
}

/// The text of one input file and the path it came from.
#[derive(Clone, Debug)]
pub struct SourceFile {
    path: PathBuf,
    text: String,
}

impl SourceFile {
    /// Reads a file.
    pub fn read(path: &Path) -> Result<Self, LoadError> {
        let text = std::fs::read_to_string(path).map_err(|e| LoadError {
            path: path.to_path_buf(),
            kind: LoadErrorKind::Io(e),
        })?;
        Ok(Self::new(path, text))
    }

    /// Wraps text already in memory; `path` names it in messages.
    pub fn new(path: impl Into<PathBuf>, text: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            text: text.into(),
        }
    }

    /// The path used in messages.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The file's text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Deserializes the whole document, turning a failure into a diagnostic with the field path.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, LoadError> {
        toml::from_str(&self.text).map_err(|e| {
            let span = e.span();
            let field = span.clone().and_then(|s| self.field_at(s));
            self.invalid(vec![Diagnostic {
                location: span.map(|s| self.locate(s.start)),
                field,
                message: e.message().trim_end().to_string(),
            }])
        })
    }

    /// A diagnostic about a value read as `Spanned`, naming `field`.
    pub fn diagnostic<T>(
        &self,
        value: &Spanned<T>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Diagnostic {
        self.diagnostic_at(value.span(), field, message)
    }

    /// A diagnostic about the bytes `span` of the file, naming `field`.
    pub fn diagnostic_at(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Diagnostic {
        Diagnostic {
            location: Some(self.locate(span.start)),
            field: Some(field.into()),
            message: message.into(),
        }
    }

    /// The error for this file holding `diagnostics`.
    pub fn invalid(&self, diagnostics: Vec<Diagnostic>) -> LoadError {
        LoadError {
            path: self.path.clone(),
            kind: LoadErrorKind::Invalid(diagnostics),
        }
    }

    /// The line and column of byte `offset`.
    pub fn locate(&self, offset: usize) -> Location {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &self.text[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Location {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        }
    }

    /// The dotted path of the innermost key or value whose span holds `span`.
    fn field_at(&self, span: Range<usize>) -> Option<String> {
        let root = DeTable::parse(&self.text).ok()?;
        table_field_at(root.get_ref(), &span)
    }
}

fn holds(outer: &Range<usize>, inner: &Range<usize>) -> bool {
    outer.start <= inner.start && inner.end <= outer.end && outer.start < outer.end
}

/// A table's own span covers only its header (`[name]`), not its body, so the search descends
/// into every child rather than pruning by span.
fn table_field_at(table: &DeTable<'_>, span: &Range<usize>) -> Option<String> {
    table.iter().find_map(|(key, value)| {
        let name = key.get_ref();
        if holds(&key.span(), span) {
            return Some(name.to_string());
        }
        match value_field_at(value.get_ref(), span) {
            Some(inner) if inner.starts_with('[') => Some(format!("{name}{inner}")),
            Some(inner) => Some(format!("{name}.{inner}")),
            None => holds(&value.span(), span).then(|| name.to_string()),
        }
    })
}

fn value_field_at(value: &DeValue<'_>, span: &Range<usize>) -> Option<String> {
    match value {
        DeValue::Table(table) => table_field_at(table, span),
        DeValue::Array(items) => {
            items.iter().enumerate().find_map(|(i, item)| {
                match value_field_at(item.get_ref(), span) {
                    Some(inner) if inner.starts_with('[') => Some(format!("[{i}]{inner}")),
                    Some(inner) => Some(format!("[{i}].{inner}")),
                    None => holds(&item.span(), span).then(|| format!("[{i}]")),
                }
            })
        }
        _ => None,
    }
}

/// A real number that TOML may write as an integer (`radius = 1`) or a float (`radius = 1.0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Real(pub f64);

impl<'de> serde::Deserialize<'de> for Real {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct RealVisitor;
        impl serde::de::Visitor<'_> for RealVisitor {
            type Value = Real;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number")
            }
            fn visit_f64<E>(self, v: f64) -> Result<Real, E> {
                Ok(Real(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Real, E> {
                Ok(Real(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Real, E> {
                Ok(Real(v as f64))
            }
        }
        deserializer.deserialize_any(RealVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Doc {
        title: String,
        #[serde(default)]
        items: Vec<Item>,
    }

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Item {
        size: Real,
    }

    fn first(err: LoadError) -> Diagnostic {
        err.diagnostics()[0].clone()
    }

    #[test]
    fn locates_lines_and_columns() {
        let src = SourceFile::new("x.toml", "a = 1\nbé = 2\n");
        assert_eq!(src.locate(0), Location { line: 1, column: 1 });
        assert_eq!(src.locate(6), Location { line: 2, column: 1 });
        // 'é' is two bytes but one column.
        assert_eq!(src.locate(10), Location { line: 2, column: 4 });
    }

    #[test]
    fn type_error_names_the_nested_field() {
        let src = SourceFile::new(
            "x.toml",
            "title = \"t\"\n[[items]]\nsize = 1\n[[items]]\nsize = \"big\"\n",
        );
        let d = first(src.parse::<Doc>().unwrap_err());
        assert_eq!(d.field.as_deref(), Some("items[1].size"));
        assert_eq!(d.location, Some(Location { line: 5, column: 8 }));
        assert!(d.message.contains("expected a number"), "{}", d.message);
    }

    #[test]
    fn unknown_key_is_named() {
        let src = SourceFile::new("x.toml", "title = \"t\"\ncolour = 3\n");
        let d = first(src.parse::<Doc>().unwrap_err());
        assert_eq!(d.field.as_deref(), Some("colour"));
        assert_eq!(d.location.map(|l| l.line), Some(2));
        assert!(
            d.message.contains("unknown field `colour`"),
            "{}",
            d.message
        );
    }

    #[test]
    fn syntax_error_has_a_location() {
        let src = SourceFile::new("x.toml", "title = \"t\"\nitems = [\n");
        let d = first(src.parse::<Doc>().unwrap_err());
        assert!(d.location.is_some());
    }

    #[test]
    fn display_puts_every_part_on_one_line() {
        let src = SourceFile::new("dir/x.toml", "title = 3\n");
        let shown = src.parse::<Doc>().unwrap_err().to_string();
        assert!(
            shown.starts_with("dir/x.toml:1:9: field `title`: "),
            "{shown}"
        );
        assert_eq!(shown.lines().count(), 1);
    }

    #[test]
    fn integers_are_real_numbers() {
        let src = SourceFile::new("x.toml", "title = \"t\"\n[[items]]\nsize = 2\n");
        let doc = src.parse::<Doc>().unwrap();
        assert_eq!(doc.items[0].size, Real(2.0));
    }
}
