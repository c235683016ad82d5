//! A small table of text cells, the form a finding's places and values take
//! for people: printed aligned in the human output, as `<table>` in HTML.

/// Rows of text cells under column headings.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Table {
    /// What the table shows, if it needs saying (`the first 8 of 38`).
    pub title: Option<String>,
    /// Column headings.
    pub columns: Vec<String>,
    /// Rows, each as long as `columns`.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column headings and no rows.
    pub fn new<S: Into<String>>(columns: impl IntoIterator<Item = S>) -> Self {
        Table {
            title: None,
            columns: columns.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    /// Adds a row, padded or cut to the number of columns.
    pub fn push(&mut self, mut row: Vec<String>) {
        row.resize(self.columns.len(), String::new());
        self.rows.push(row);
    }

    /// The table as aligned text, every line starting with `indent`: the
    /// title, the headings, then the rows; the first column left-aligned,
    /// the others right-aligned (they hold numbers).
    ///
    /// ```
    /// let mut t = cel_report::Table::new(["channel", "min"]);
    /// t.push(vec!["R".into(), "0.55".into()]);
    /// t.push(vec!["A".into(), "1".into()]);
    /// assert_eq!(t.to_text("  "), "  channel   min\n  R        0.55\n  A           1\n");
    /// ```
    pub fn to_text(&self, indent: &str) -> String {
        let width = |c: usize| {
            std::iter::once(&self.columns[c])
                .chain(self.rows.iter().map(|r| &r[c]))
                .map(|s| s.chars().count())
                .max()
                .unwrap_or(0)
        };
        let widths: Vec<usize> = (0..self.columns.len()).map(width).collect();
        let line = |cells: &[String]| {
            let mut text = String::from(indent);
            for (c, cell) in cells.iter().enumerate() {
                let pad = widths[c] - cell.chars().count();
                if c == 0 {
                    text.push_str(cell);
                    text.extend(std::iter::repeat_n(' ', pad));
                } else {
                    text.push_str("  ");
                    text.extend(std::iter::repeat_n(' ', pad));
                    text.push_str(cell);
                }
            }
            text.trim_end().to_string() + "\n"
        };
        let mut out = String::new();
        if let Some(title) = &self.title {
            out.push_str(indent);
            out.push_str(title);
            out.push('\n');
        }
        out.push_str(&line(&self.columns));
        for row in &self.rows {
            out.push_str(&line(row));
        }
        out
    }
}
