//! Rows gathered per communication point and sent in columnar batches.

/// One logged series: its entity path and the label (name and unit).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub entity: String,
    pub label: String,
}

/// Column buffers: a time column and one value column per series.
#[derive(Clone, Debug, Default)]
pub struct Columns {
    pub times: Vec<f64>,
    pub values: Vec<Vec<f64>>,
}

impl Columns {
    pub fn new(n_series: usize, capacity: usize) -> Self {
        Columns {
            times: Vec::with_capacity(capacity),
            values: (0..n_series)
                .map(|_| Vec::with_capacity(capacity))
                .collect(),
        }
    }

    /// Append one row (values in series order; missing ones are NaN).
    #[inline]
    pub fn push(&mut self, t: f64, row: impl IntoIterator<Item = f64>) {
        self.times.push(t);
        let mut it = row.into_iter();
        for col in self.values.iter_mut() {
            col.push(it.next().unwrap_or(f64::NAN));
        }
    }

    pub fn len(&self) -> usize {
        self.times.len()
    }

    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Take the rows out, leaving the buffers empty with their capacity.
    pub fn drain(&mut self) -> Columns {
        let cap = self.times.capacity();
        let out = Columns {
            times: std::mem::replace(&mut self.times, Vec::with_capacity(cap)),
            values: self
                .values
                .iter_mut()
                .map(|c| std::mem::replace(c, Vec::with_capacity(cap)))
                .collect(),
        };
        out
    }
}

/// A text row (FMI call or event) with its time and severity.
#[derive(Clone, Debug, PartialEq)]
pub struct TextRow {
    pub t: f64,
    pub level: &'static str,
    pub text: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_keep_rows_aligned_and_drain_empties() {
        let mut c = Columns::new(3, 4);
        c.push(0.0, [1.0, 2.0, 3.0]);
        c.push(0.1, [4.0, 5.0]);
        assert_eq!(c.len(), 2);
        assert_eq!(c.values[1], vec![2.0, 5.0]);
        assert!(c.values[2][1].is_nan());
        let d = c.drain();
        assert!(c.is_empty());
        assert_eq!(d.times, vec![0.0, 0.1]);
        assert_eq!(d.values[0], vec![1.0, 4.0]);
    }
}
