//! The interactive prompt: line editing with history, tab completion of the
//! commands, `component.variable` names and event names; Ctrl-C stops a
//! running `continue` at the last completed communication point, Ctrl-D or
//! `quit` ends the session.

use super::command::{EVENTS, HELP};
use rustyline::completion::Completer;
use rustyline::error::ReadlineError;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::history::DefaultHistory;
use rustyline::validate::Validator;
use rustyline::{Context, Editor, Helper};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// Completion: the first word from the commands, the others from the
/// variable names (and events after `break on`).
pub struct Names {
    pub variables: Vec<String>,
    pub components: Vec<String>,
}

impl Names {
    /// The candidates for the word being typed in `line` (cursor at the end).
    pub fn candidates(&self, line: &str) -> (usize, Vec<String>) {
        let start = line.rfind(char::is_whitespace).map_or(0, |i| i + 1);
        let word = &line[start..];
        let before: Vec<&str> = line[..start].split_whitespace().collect();
        let pool: Vec<String> = match before.as_slice() {
            [] => HELP.iter().map(|(n, _, _)| n.to_string()).collect(),
            ["break"] => ["when", "at", "on"].iter().map(|s| s.to_string()).collect(),
            ["break", "on"] => EVENTS.iter().map(|n| n.to_string()).collect(),
            ["break", "on", _] | ["info"] => {
                let mut v = self.components.clone();
                if before == ["info"] {
                    v.extend(["breakpoints", "checkpoints", "branches"].map(String::from));
                }
                v
            }
            ["help"] => HELP.iter().map(|(n, _, _)| n.to_string()).collect(),
            _ => self.variables.clone(),
        };
        let mut found: Vec<String> = pool.into_iter().filter(|c| c.starts_with(word)).collect();
        found.sort();
        found.dedup();
        (start, found)
    }
}

impl Completer for Names {
    type Candidate = String;
    fn complete(
        &self,
        line: &str,
        pos: usize,
        _ctx: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<String>)> {
        Ok(self.candidates(&line[..pos]))
    }
}

impl Hinter for Names {
    type Hint = String;
}
impl Highlighter for Names {}
impl Validator for Names {}
impl Helper for Names {}

/// What the prompt read.
pub enum Read {
    Line(String),
    /// Ctrl-C at the prompt: nothing to stop, ask again.
    Interrupted,
    End,
}

pub struct Prompt {
    editor: Editor<Names, DefaultHistory>,
    /// Set by SIGINT (Ctrl-C while a command runs in cooked mode).
    pub interrupt: Arc<AtomicBool>,
}

impl Prompt {
    pub fn new(names: Names) -> Result<Prompt, String> {
        let mut editor =
            Editor::<Names, DefaultHistory>::new().map_err(|e| format!("line editor: {e}"))?;
        editor.set_helper(Some(names));
        let interrupt = Arc::new(AtomicBool::new(false));
        signal_hook::flag::register(libc::SIGINT, Arc::clone(&interrupt))
            .map_err(|e| format!("Ctrl-C handler: {e}"))?;
        Ok(Prompt { editor, interrupt })
    }

    pub fn read(&mut self) -> Read {
        match self.editor.readline("(hsdbg) ") {
            Ok(l) => {
                if !l.trim().is_empty() {
                    let _ = self.editor.add_history_entry(l.as_str());
                }
                Read::Line(l)
            }
            Err(ReadlineError::Interrupted) => Read::Interrupted,
            Err(_) => Read::End,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn completion_follows_the_position_in_the_command() {
        let n = Names {
            variables: vec![
                "axis.x_table".into(),
                "axis.x_ref".into(),
                "guide.H_film".into(),
            ],
            components: vec!["axis".into(), "guide".into()],
        };
        assert_eq!(n.candidates("cont"), (0, vec!["continue".to_string()]));
        assert_eq!(
            n.candidates("print axis.x_"),
            (
                6,
                vec!["axis.x_ref".to_string(), "axis.x_table".to_string()]
            )
        );
        assert_eq!(n.candidates("break on sl"), (9, vec!["slip".to_string()]));
        assert_eq!(n.candidates("info g"), (5, vec!["guide".to_string()]));
        assert!(n.candidates("print zz").1.is_empty());
    }
}
