//! Display lists (OpenGL 1.5 §5.4): lists of compiled commands, replayed by
//! `glCallList`/`glCallLists`.
//!
//! A compiled command is the closure an entry point would have run, with
//! its arguments already converted (and any client memory it reads already
//! copied), so replaying a list skips the C boundary and argument checks.
//! Errors are raised when the list is executed, as the spec says. Commands
//! that the spec executes immediately even while compiling (queries,
//! `glFlush`, pixel storage, client state, list management) never reach a
//! list. A run of per-vertex commands with nothing else between them is
//! kept as a vertex block ([`block`]), which replay copies into the vertex
//! batch.

use std::collections::BTreeMap;
use std::sync::Arc;

use block::{BlockBuilder, VertexBlock};

use super::context::Context;
use super::error::{GlError, GlResult};
use crate::abi::gl::{GL_COMPILE, GL_COMPILE_AND_EXECUTE};
use crate::abi::types::GLenum;

mod block;

/// `GL_MAX_LIST_NESTING`.
pub const MAX_LIST_NESTING: usize = 64;

/// What a command does when it runs.
pub type CommandFn = dyn Fn(&mut Context) -> GlResult + Send + Sync;

/// One compiled command. The per-vertex commands, most of what a list
/// holds, are stored inline and replayed without a call through a pointer;
/// every other command keeps the closure its entry point would have run.
/// A command is 16 bytes: the per-vertex forms inline keep three
/// components, the fourth being the default one (w = 1, alpha = 1, q = 1);
/// the rare ones with another fourth component are stored out of line.
/// A run of at least [`block::MIN_BLOCK_VERTICES`] vertices becomes one
/// [`Compiled::Block`] when the run ends.
#[derive(Clone)]
pub enum Compiled {
    /// `glVertex` with w = 1.
    Vertex([f32; 3]),
    /// `glColor` with alpha = 1.
    Color([f32; 3]),
    /// `glNormal`.
    Normal([f32; 3]),
    /// `glTexCoord` with q = 1.
    TexCoord([f32; 3]),
    /// `glVertex`, `glColor` or `glTexCoord` with any fourth component.
    Wide(Box<(Attribute, [f32; 4])>),
    Command(Arc<Recorded>),
    /// A run of per-vertex commands (see [`block`]).
    Block(Box<VertexBlock>),
}

/// Which per-vertex command a [`Compiled::Wide`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attribute {
    Vertex,
    Color,
    TexCoord,
}

impl Compiled {
    /// The compiled form of a per-vertex command: inline when its fourth
    /// component is 1.
    pub fn attribute(a: Attribute, v: [f32; 4]) -> Compiled {
        let [x, y, z, w] = v;
        // Compared by bits: -0.0 or a NaN must be replayed as given.
        if w.to_bits() != 1.0f32.to_bits() {
            return Compiled::Wide(Box::new((a, v)));
        }
        match a {
            Attribute::Vertex => Compiled::Vertex([x, y, z]),
            Attribute::Color => Compiled::Color([x, y, z]),
            Attribute::TexCoord => Compiled::TexCoord([x, y, z]),
        }
    }
}

/// A compiled command other than the per-vertex ones.
pub struct Recorded {
    pub name: &'static str,
    /// Allowed between `glBegin` and `glEnd`.
    pub anywhere: bool,
    pub run: Box<CommandFn>,
}

/// `glVertex` (what the misuse report watches, then the vertex).
#[inline(always)]
pub fn run_vertex(ctx: &mut Context, v: [f32; 4]) {
    if super::diagnostics::enabled() {
        super::diagnostics::on_vertex(ctx);
    }
    ctx.vertex(glam::Vec4::from_array(v));
}

/// Runs a compiled command as its entry point would have (the per-vertex
/// ones are legal anywhere and raise no error).
#[inline]
pub fn run_compiled(ctx: &mut Context, c: &Compiled) {
    if super::diagnostics::enabled() {
        replay::<true>(ctx, c);
    } else {
        replay::<false>(ctx, c);
    }
}

/// [`run_compiled`], with the misuse report's vertex hook (`WATCH`) decided
/// by the caller: once per list in [`Context::call_list`], so that a
/// replayed vertex goes straight to the vertex path.
#[inline(always)]
fn replay<const WATCH: bool>(ctx: &mut Context, c: &Compiled) {
    let vertex = |ctx: &mut Context, v: glam::Vec4| {
        if WATCH {
            super::diagnostics::on_vertex(ctx);
        }
        ctx.vertex(v);
    };
    match c {
        Compiled::Vertex([x, y, z]) => vertex(ctx, glam::Vec4::new(*x, *y, *z, 1.0)),
        Compiled::Color([r, g, b]) => ctx.set_color(glam::Vec4::new(*r, *g, *b, 1.0)),
        Compiled::Normal(n) => ctx.set_normal(glam::Vec3::from_array(*n)),
        Compiled::TexCoord([s, t, r]) => ctx.set_texcoord(glam::Vec4::new(*s, *t, *r, 1.0)),
        Compiled::Wide(w) => match **w {
            (Attribute::Vertex, v) => vertex(ctx, glam::Vec4::from_array(v)),
            (Attribute::Color, c) => ctx.set_color(glam::Vec4::from_array(c)),
            (Attribute::TexCoord, t) => ctx.set_texcoord(glam::Vec4::from_array(t)),
        },
        Compiled::Command(r) => run_command(ctx, r.anywhere, &*r.run),
        Compiled::Block(b) => ctx.replay_block::<WATCH>(b),
    }
}

struct Compiling {
    id: u32,
    execute: bool,
    commands: Vec<Compiled>,
    /// The run of per-vertex commands since the last other command.
    run: BlockBuilder,
}

pub struct DisplayLists {
    lists: BTreeMap<u32, Arc<Vec<Compiled>>>,
    compiling: Option<Compiling>,
    pub base: u32,
    nesting: usize,
    /// Runs of per-vertex commands are compiled into vertex blocks (off:
    /// kept as commands, for the tests that compare the two).
    blocks: bool,
    /// Blocks replayed into the vertex batch so far (for the tests).
    blocks_fed: u64,
    /// Points of blocks skipped outside the view volume without a copy
    /// into the batch (for the tests).
    points_skipped: u64,
}

impl Default for DisplayLists {
    fn default() -> DisplayLists {
        DisplayLists {
            lists: BTreeMap::new(),
            compiling: None,
            base: 0,
            nesting: 0,
            blocks: true,
            blocks_fed: 0,
            points_skipped: 0,
        }
    }
}

/// Runs a command as the boundary would: illegal between `glBegin`/`glEnd`
/// unless `anywhere`; its error is recorded.
pub fn run_command(ctx: &mut Context, anywhere: bool, f: &CommandFn) {
    let r = if !anywhere && ctx.in_begin_end() {
        Err(GlError::InvalidOperation)
    } else {
        f(ctx)
    };
    if let Err(e) = r {
        ctx.record_error(e);
    }
}

/// A command as it arrives from its entry point: run now, or (while a list
/// is being compiled) recorded, and run too under `GL_COMPILE_AND_EXECUTE`.
pub fn run_or_record<F>(ctx: &mut Context, name: &'static str, anywhere: bool, f: F)
where
    F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
{
    match ctx.lists().compiling() {
        None => run_command(ctx, anywhere, &f),
        Some(execute) => {
            let recorded = Arc::new(Recorded {
                name,
                anywhere,
                run: Box::new(f),
            });
            ctx.lists_mut().record(Compiled::Command(Arc::clone(&recorded)));
            if execute {
                run_command(ctx, anywhere, &*recorded.run);
            }
        }
    }
}

/// A per-vertex command as it arrives: `immediate` now, or (while a list is
/// being compiled) `compiled()` recorded inline, and run too under
/// `GL_COMPILE_AND_EXECUTE`. `immediate` does what [`run_compiled`] does with
/// `compiled()`, as direct code.
#[inline]
pub fn attribute_or_record(
    ctx: &mut Context,
    compiled: impl FnOnce() -> Compiled,
    immediate: impl FnOnce(&mut Context),
) {
    match ctx.lists().compiling() {
        None => immediate(ctx),
        Some(execute) => {
            let c = compiled();
            if execute {
                run_compiled(ctx, &c);
            }
            ctx.lists_mut().record(c);
        }
    }
}

impl DisplayLists {
    /// `Some(execute_too)` while a list is being compiled.
    pub fn compiling(&self) -> Option<bool> {
        self.compiling.as_ref().map(|c| c.execute)
    }

    pub fn record(&mut self, c: Compiled) {
        let blocks = self.blocks;
        if let Some(list) = self.compiling.as_mut() {
            if blocks && block::per_vertex(&c) {
                list.run.add(c);
            } else {
                list.run.finish_into(&mut list.commands);
                list.commands.push(c);
            }
        }
    }

    /// Whether lists compiled from now on keep runs of per-vertex commands
    /// as vertex blocks (the default) or as commands (for the tests that
    /// compare the two).
    pub fn set_vertex_blocks(&mut self, on: bool) {
        self.blocks = on;
    }

    /// How many vertex blocks were replayed into the vertex batch so far.
    pub fn blocks_fed(&self) -> u64 {
        self.blocks_fed
    }

    /// How many points of blocks were skipped outside the view volume
    /// without being copied into the vertex batch so far.
    pub fn points_skipped(&self) -> u64 {
        self.points_skipped
    }

    /// `GL_LIST_INDEX` and `GL_LIST_MODE`.
    pub fn current(&self) -> (u32, GLenum) {
        match &self.compiling {
            Some(c) => (c.id, if c.execute { GL_COMPILE_AND_EXECUTE } else { GL_COMPILE }),
            None => (0, 0),
        }
    }

    pub fn is_list(&self, id: u32) -> bool {
        self.lists.contains_key(&id)
    }

    /// `glGenLists`: the first of `range` consecutive unused names, or 0;
    /// each name becomes an empty list (§5.4).
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        let range = range as u32;
        let mut first = 1u32;
        loop {
            let Some(last) = first.checked_add(range - 1) else {
                return Ok(0);
            };
            // The first used name in first..=last, if any.
            match self.lists.range(first..=last).next().map(|(k, _)| *k) {
                None => {
                    let empty = Arc::new(Vec::new());
                    for id in first..=last {
                        self.lists.insert(id, Arc::clone(&empty));
                    }
                    return Ok(first);
                }
                Some(k) => match k.checked_add(1) {
                    Some(next) => first = next,
                    None => return Ok(0),
                },
            }
        }
    }

    /// `glDeleteLists`.
    pub fn delete_lists(&mut self, list: u32, range: i32) -> GlResult {
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        let last = list.saturating_add((range as u32).saturating_sub(1));
        if range > 0 {
            let doomed: Vec<u32> = self.lists.range(list..=last).map(|(k, _)| *k).collect();
            for k in doomed {
                self.lists.remove(&k);
            }
        }
        Ok(())
    }

    /// `glNewList`.
    pub fn new_list(&mut self, id: u32, mode: GLenum) -> GlResult {
        if id == 0 {
            return Err(GlError::InvalidValue);
        }
        let execute = match mode {
            GL_COMPILE => false,
            GL_COMPILE_AND_EXECUTE => true,
            _ => return Err(GlError::InvalidEnum),
        };
        if self.compiling.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.compiling = Some(Compiling {
            id,
            execute,
            commands: Vec::new(),
            run: BlockBuilder::default(),
        });
        Ok(())
    }

    /// `glEndList`: the list replaces any earlier one of that name.
    pub fn end_list(&mut self) -> GlResult {
        let mut c = self.compiling.take().ok_or(GlError::InvalidOperation)?;
        c.run.finish_into(&mut c.commands);
        // Kept in its own allocation (an `Arc<[_]>` would copy it, doubling
        // the peak memory of a long list); the spare capacity is returned.
        c.commands.shrink_to_fit();
        self.lists.insert(c.id, Arc::new(c.commands));
        Ok(())
    }

    fn get(&self, id: u32) -> Option<Arc<Vec<Compiled>>> {
        self.lists.get(&id).cloned()
    }
}

impl Context {
    /// `glCallList`: runs a list's commands (a list that does not exist does
    /// nothing). Calls nested deeper than `GL_MAX_LIST_NESTING` are ignored.
    pub fn call_list(&mut self, id: u32) {
        if self.lists().nesting >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = self.lists().get(id) else {
            return;
        };
        self.lists_mut().nesting += 1;
        // The report's mode is read once for the whole list (it is set once
        // per process), not at every vertex.
        if super::diagnostics::enabled() {
            list.iter().for_each(|c| replay::<true>(self, c));
        } else {
            list.iter().for_each(|c| replay::<false>(self, c));
        }
        self.lists_mut().nesting -= 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_compiled_command_is_16_bytes() {
        assert_eq!(std::mem::size_of::<Compiled>(), 16);
    }

    #[test]
    fn per_vertex_commands_keep_a_fourth_component_that_is_not_one() {
        assert!(matches!(
            Compiled::attribute(Attribute::Vertex, [1.0, 2.0, 3.0, 1.0]),
            Compiled::Vertex([1.0, 2.0, 3.0])
        ));
        for w in [0.5, -1.0, 0.0, -0.0, f32::NAN] {
            match Compiled::attribute(Attribute::Color, [0.25, 0.5, 0.75, w]) {
                Compiled::Wide(b) => {
                    assert_eq!(b.0, Attribute::Color);
                    assert_eq!(b.1[3].to_bits(), w.to_bits());
                }
                _ => panic!("alpha {w} must be kept"),
            }
        }
    }

    #[test]
    fn gen_lists_finds_free_ranges() {
        let mut l = DisplayLists::default();
        assert_eq!(l.gen_lists(3), Ok(1));
        assert_eq!(l.gen_lists(2), Ok(4));
        l.delete_lists(2, 1).unwrap();
        assert_eq!(l.gen_lists(1), Ok(2));
        assert_eq!(l.gen_lists(0), Ok(0));
        assert_eq!(l.gen_lists(-1), Err(GlError::InvalidValue));
    }

    #[test]
    fn new_and_end_list_errors() {
        let mut l = DisplayLists::default();
        assert_eq!(l.end_list(), Err(GlError::InvalidOperation));
        assert_eq!(l.new_list(0, GL_COMPILE), Err(GlError::InvalidValue));
        assert_eq!(l.new_list(1, 0x1234), Err(GlError::InvalidEnum));
        l.new_list(1, GL_COMPILE).unwrap();
        assert_eq!(l.new_list(2, GL_COMPILE), Err(GlError::InvalidOperation));
        l.end_list().unwrap();
        assert!(l.is_list(1));
    }
}
