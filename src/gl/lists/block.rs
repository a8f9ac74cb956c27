//! Vertex blocks: a run of per-vertex commands (`glVertex`, `glColor`,
//! `glNormal`, `glTexCoord`) compiled into a list with nothing else between
//! them, kept as the positions and the attributes the run sets, one value
//! per vertex, instead of one command per call (as Mesa compiles a list's
//! vertices into a vertex buffer).
//!
//! A block means exactly what its commands meant: vertex `i` is drawn with
//! the values the run had set before it, and an attribute not yet set by
//! the run is the caller's current one; after the block, each attribute it
//! set is left current with the last value set (even one set after its
//! last vertex), and the others are untouched. Replayed into a primitive
//! whose vertices go through the vertex batch, the block is copied into the
//! batch a chunk at a time ([`Context::replay_block`]); anywhere else (the
//! scalar paths, outside `glBegin`/`glEnd`, with the misuse report on) it
//! is replayed as the commands it was compiled from.

use glam::{Vec3, Vec4};

use super::super::context::Context;
use super::{Attribute, Compiled};
use crate::pipeline::vertex_batch::{Column, points_outside_run};

/// Per-vertex commands are held back as commands until a run has this
/// many vertices: a shorter run (a `glBegin` per triangle) gains little
/// from a block and its commands are smaller.
pub const MIN_BLOCK_VERTICES: usize = 8;

/// The values of one attribute for vertices `first..count` of a block, a
/// column per component (the batch's own layout: replay copies a column
/// at a time, and tests positions eight at a time where they lie).
#[derive(Clone)]
pub struct Stream {
    /// The first vertex drawn with a value the block set; those before
    /// take the caller's current value.
    first: usize,
    /// x, y and z, one column each: a value per vertex, or one entry for
    /// them all.
    xyz: [Vec<f32>; 3],
    /// The fourth components, when some is not 1 (bits compared).
    w: Option<Vec<f32>>,
    /// The value left current after the block.
    last: [f32; 4],
}

impl Stream {
    /// Vertex `i`'s value (`i >= first`).
    fn at(&self, i: usize) -> [f32; 4] {
        let k = if self.xyz[0].len() == 1 { 0 } else { i - self.first };
        let [x, y, z] = self.xyz.each_ref().map(|c| c[k]);
        [x, y, z, self.w.as_ref().map_or(1.0, |w| w[k])]
    }

    /// Vertices `from..from + n` (all at or past `first`) as a batch column.
    fn column(&self, from: usize, n: usize) -> Column<'_> {
        if self.xyz[0].len() == 1 {
            return Column::Constant(self.at(self.first));
        }
        let k = from - self.first;
        Column::PerVertex(
            self.xyz.each_ref().map(|c| &c[k..k + n]),
            self.w.as_ref().map(|w| &w[k..k + n]),
        )
    }

    /// Limits `n` so that vertices `from..from + n` lie on one side of
    /// `first`.
    fn limit(&self, from: usize, n: &mut usize) {
        if from < self.first {
            *n = (*n).min(self.first - from);
        }
    }

    /// Vertices `from..from + n` (on one side of `first`) as a batch column.
    fn column_or_current(&self, from: usize, n: usize) -> Column<'_> {
        if from < self.first {
            Column::Current
        } else {
            self.column(from, n)
        }
    }
}

/// A compiled run of per-vertex commands.
#[derive(Clone)]
pub struct VertexBlock {
    count: usize,
    /// Every vertex's position (`first` is 0).
    position: Stream,
    color: Option<Stream>,
    normal: Option<Stream>,
    texcoord: Option<Stream>,
}

/// One attribute of a block being compiled.
#[derive(Default)]
struct StreamBuilder {
    first: Option<usize>,
    xyz: [Vec<f32>; 3],
    w: Option<Vec<f32>>,
    current: Option<[f32; 4]>,
}

impl StreamBuilder {
    /// A vertex is drawn (the `n`th): it takes the current value, if the
    /// run has set one.
    #[inline(always)]
    fn on_vertex(&mut self, n: usize) {
        let Some(v) = self.current else { return };
        self.first.get_or_insert(n);
        let [x, y, z, w] = v;
        if self.w.is_none() && w.to_bits() != 1.0f32.to_bits() {
            self.w = Some(vec![1.0; self.xyz[0].len()]);
        }
        if let Some(ws) = &mut self.w {
            ws.push(w);
        }
        for (c, v) in self.xyz.iter_mut().zip([x, y, z]) {
            c.push(v);
        }
    }

    fn finish(mut self, count: usize) -> Option<Stream> {
        let last = self.current?;
        let same = |c: &Vec<f32>| c.windows(2).all(|p| p[0].to_bits() == p[1].to_bits());
        let constant = self.xyz.iter().all(same) && self.w.as_ref().is_none_or(same);
        let columns = self.xyz.iter_mut().chain(self.w.as_mut());
        for c in columns {
            if constant {
                c.truncate(1);
            }
            c.shrink_to_fit();
        }
        Some(Stream {
            first: self.first.unwrap_or(count),
            xyz: self.xyz,
            w: self.w,
            last,
        })
    }
}

/// A run of per-vertex commands being compiled: held as commands while it
/// is short, as a block once it has [`MIN_BLOCK_VERTICES`] vertices.
#[derive(Default)]
pub struct BlockBuilder {
    held: Vec<Compiled>,
    held_vertices: usize,
    /// Becomes a block (the held commands moved into it).
    block: Option<Box<Building>>,
}

#[derive(Default)]
struct Building {
    count: usize,
    position: StreamBuilder,
    color: StreamBuilder,
    normal: StreamBuilder,
    texcoord: StreamBuilder,
}

impl Building {
    #[inline]
    fn add(&mut self, c: &Compiled) {
        let (a, v) = match c {
            Compiled::Vertex([x, y, z]) => (Attribute::Vertex, [*x, *y, *z, 1.0]),
            Compiled::Color([r, g, b]) => (Attribute::Color, [*r, *g, *b, 1.0]),
            Compiled::Normal([x, y, z]) => {
                self.normal.current = Some([*x, *y, *z, 1.0]);
                return;
            }
            Compiled::TexCoord([s, t, r]) => (Attribute::TexCoord, [*s, *t, *r, 1.0]),
            Compiled::Wide(w) => **w,
            Compiled::Command(_) | Compiled::Block(_) => return,
        };
        match a {
            Attribute::Color => self.color.current = Some(v),
            Attribute::TexCoord => self.texcoord.current = Some(v),
            Attribute::Vertex => {
                self.position.current = Some(v);
                let n = self.count;
                self.position.on_vertex(n);
                self.color.on_vertex(n);
                self.normal.on_vertex(n);
                self.texcoord.on_vertex(n);
                self.count += 1;
            }
        }
    }

    fn finish(self) -> VertexBlock {
        let count = self.count;
        VertexBlock {
            count,
            position: self.position.finish(count).expect("a block has vertices"),
            color: self.color.finish(count),
            normal: self.normal.finish(count),
            texcoord: self.texcoord.finish(count),
        }
    }
}

/// Whether `c` is a per-vertex command a block can hold.
pub fn per_vertex(c: &Compiled) -> bool {
    !matches!(c, Compiled::Command(_) | Compiled::Block(_))
}

impl BlockBuilder {
    /// Adds a per-vertex command to the run.
    pub fn add(&mut self, c: Compiled) {
        if let Some(b) = &mut self.block {
            b.add(&c);
            return;
        }
        if matches!(&c, Compiled::Vertex(_)) || matches!(&c, Compiled::Wide(w) if w.0 == Attribute::Vertex) {
            self.held_vertices += 1;
        }
        self.held.push(c);
        if self.held_vertices >= MIN_BLOCK_VERTICES {
            let mut b = Box::<Building>::default();
            for c in self.held.drain(..) {
                b.add(&c);
            }
            self.held_vertices = 0;
            self.block = Some(b);
        }
    }

    /// Ends the run: its commands, appended to `out`.
    pub fn finish_into(&mut self, out: &mut Vec<Compiled>) {
        match self.block.take() {
            Some(b) => out.push(Compiled::Block(Box::new(b.finish()))),
            None => out.append(&mut self.held),
        }
        self.held_vertices = 0;
    }
}

/// Vertices `from..from + n` of an attribute the block may not set.
fn column_of(s: Option<&Stream>, from: usize, n: usize) -> Column<'_> {
    s.map_or(Column::Current, |s| s.column_or_current(from, n))
}

impl Context {
    /// Replays a block: into the vertex batch when the current primitive
    /// uses it, else as the commands it was compiled from (`WATCH`: the
    /// misuse report's vertex hook is on).
    pub(super) fn replay_block<const WATCH: bool>(&mut self, b: &VertexBlock) {
        let mut skipped = 0;
        let fed = !WATCH
            && self.feed_batch(
                b.count,
                |setup, depth_clamp, from| {
                    let n = b.count - from;
                    let k = points_outside_run(setup, b.position.column(from, n), n, depth_clamp);
                    skipped += k;
                    k
                },
                |batch, current, from| {
                    // A chunk that fits and lies on one side of each stream's
                    // first vertex.
                    let mut n = (b.count - from).min(batch.room());
                    for s in [&b.color, &b.normal, &b.texcoord].into_iter().flatten() {
                        s.limit(from, &mut n);
                    }
                    batch.push_run(
                        n,
                        current,
                        b.position.column(from, n),
                        column_of(b.color.as_ref(), from, n),
                        column_of(b.normal.as_ref(), from, n),
                        column_of(b.texcoord.as_ref(), from, n),
                    );
                    n
                },
            );
        if fed {
            let lists = self.lists_mut();
            lists.blocks_fed += 1;
            lists.points_skipped += skipped as u64;
        } else {
            for i in 0..b.count {
                self.set_block_attributes(b, i);
                let v = Vec4::from_array(b.position.at(i));
                if WATCH {
                    super::super::diagnostics::on_vertex(self);
                }
                self.vertex(v);
            }
        }
        // What the run left current.
        if let Some(s) = &b.color {
            self.set_color(Vec4::from_array(s.last));
        }
        if let Some(s) = &b.normal {
            self.set_normal(Vec3::from_slice(&s.last));
        }
        if let Some(s) = &b.texcoord {
            self.set_texcoord(Vec4::from_array(s.last));
        }
    }

    /// Sets the attributes vertex `i` of `b` is drawn with (those the block
    /// has set by then).
    fn set_block_attributes(&mut self, b: &VertexBlock, i: usize) {
        if let Some(s) = b.color.as_ref().filter(|s| i >= s.first) {
            self.set_color(Vec4::from_array(s.at(i)));
        }
        if let Some(s) = b.normal.as_ref().filter(|s| i >= s.first) {
            self.set_normal(Vec3::from_slice(&s.at(i)));
        }
        if let Some(s) = b.texcoord.as_ref().filter(|s| i >= s.first) {
            self.set_texcoord(Vec4::from_array(s.at(i)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(x: f32) -> Compiled {
        Compiled::Vertex([x, 0.0, 0.0])
    }

    fn run(commands: Vec<Compiled>) -> Vec<Compiled> {
        let mut b = BlockBuilder::default();
        commands.into_iter().for_each(|c| b.add(c));
        let mut out = Vec::new();
        b.finish_into(&mut out);
        out
    }

    #[test]
    fn a_short_run_stays_commands() {
        let out = run((0..MIN_BLOCK_VERTICES - 1).map(|i| vertex(i as f32)).collect());
        assert_eq!(out.len(), MIN_BLOCK_VERTICES - 1);
        assert!(out.iter().all(|c| matches!(c, Compiled::Vertex(_))));
    }

    #[test]
    fn a_block_keeps_what_each_vertex_is_drawn_with() {
        // The normal is set once, before the third vertex; the colour at
        // every vertex but the last value after them; texture coordinates
        // never; one vertex has w = 2.
        let mut commands = Vec::new();
        for i in 0..20 {
            if i == 2 {
                commands.push(Compiled::Normal([0.0, 1.0, 0.0]));
            }
            commands.push(Compiled::Color([i as f32, 0.0, 0.0]));
            commands.push(match i {
                5 => Compiled::attribute(Attribute::Vertex, [5.0, 0.0, 0.0, 2.0]),
                _ => vertex(i as f32),
            });
        }
        commands.push(Compiled::attribute(Attribute::Color, [9.0, 9.0, 9.0, 0.5]));
        let out = run(commands);
        let [Compiled::Block(b)] = &out[..] else {
            panic!("one block")
        };
        assert_eq!(b.count, 20);
        assert_eq!(b.position.at(5), [5.0, 0.0, 0.0, 2.0]);
        assert_eq!(b.position.at(6), [6.0, 0.0, 0.0, 1.0]);
        let color = b.color.as_ref().unwrap();
        assert_eq!(
            (color.first, color.at(7), color.last),
            (0, [7.0, 0.0, 0.0, 1.0], [9.0, 9.0, 9.0, 0.5])
        );
        assert!(color.w.is_none(), "every alpha drawn is 1");
        let normal = b.normal.as_ref().unwrap();
        assert_eq!(normal.first, 2);
        assert!(normal.xyz.iter().all(|c| c.len() == 1), "the same normal is kept once");
        assert_eq!(normal.at(19), [0.0, 1.0, 0.0, 1.0]);
        assert!(b.texcoord.is_none());
    }
}
