//! Occlusion queries (OpenGL 1.5 §4.1.6 and §6.1.12, `ARB_occlusion_query`):
//! query objects that count the fragments passing the stencil and depth
//! tests between `glBeginQuery` and `glEndQuery`.
//!
//! Rendering is synchronous here, so a result is available as soon as its
//! query has ended (after the scene is flushed).

use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use super::context::Context;
use super::error::{GlError, GlResult, check_enum};
use crate::abi::glext::{
    GL_CURRENT_QUERY, GL_QUERY_COUNTER_BITS, GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE, GL_SAMPLES_PASSED,
};
use crate::abi::types::GLenum;

/// `GL_QUERY_COUNTER_BITS` (as Mesa's llvmpipe reports).
pub const COUNTER_BITS: i64 = 64;

/// The running count of the active query, shared with the fragment stage
/// (which may run on several threads). Setups compare equal when they
/// count into the same counter.
#[derive(Clone, Debug, Default)]
pub struct SampleCounter(pub Arc<AtomicU64>);

impl SampleCounter {
    pub fn add(&self, n: u64) {
        self.0.fetch_add(n, Ordering::Relaxed);
    }

    pub fn get(&self) -> u64 {
        self.0.load(Ordering::Relaxed)
    }
}

impl PartialEq for SampleCounter {
    fn eq(&self, o: &SampleCounter) -> bool {
        Arc::ptr_eq(&self.0, &o.0)
    }
}

impl Eq for SampleCounter {}

/// The active query: its name and counter.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ActiveQuery {
    pub id: u32,
    pub counter: SampleCounter,
}

/// Query objects: the names that have been begun, with their results.
#[derive(Debug, Default)]
pub struct QueryObjects {
    results: BTreeMap<u32, u64>,
    /// The highest name handed out by `glGenQueries` so far.
    last_generated: u32,
}

impl QueryObjects {
    /// `glGenQueries`: `n` names no query object has (generated names
    /// become query objects only when begun, so nothing is stored).
    pub fn gen_names(&mut self, n: i32) -> GlResult<std::ops::Range<u32>> {
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        let highest = self.results.keys().next_back().copied().unwrap_or(0);
        let first = self.last_generated.max(highest) + 1;
        let end = first.checked_add(n as u32).ok_or(GlError::OutOfMemory)?;
        self.last_generated = end - 1;
        Ok(first..end)
    }

    /// `glIsQuery`: a name that has been begun (as in Mesa).
    pub fn is_query(&self, id: u32) -> bool {
        self.results.contains_key(&id)
    }
}

fn check_target(target: GLenum) -> GlResult {
    check_enum(target == GL_SAMPLES_PASSED)
}

/// `glBeginQuery`.
pub fn begin(ctx: &mut Context, target: GLenum, id: u32) -> GlResult {
    check_target(target)?;
    if id == 0 || ctx.state().occlusion.is_some() {
        return Err(GlError::InvalidOperation);
    }
    // A name glGenQueries did not return is accepted too (compatibility
    // profile, as Mesa has it).
    ctx.queries.results.insert(id, 0);
    ctx.flush_batch();
    ctx.state_mut().occlusion = Some(ActiveQuery {
        id,
        counter: SampleCounter::default(),
    });
    Ok(())
}

/// `glEndQuery`.
pub fn end(ctx: &mut Context, target: GLenum) -> GlResult {
    check_target(target)?;
    let Some(active) = ctx.state().occlusion.clone() else {
        return Err(GlError::InvalidOperation);
    };
    // Everything drawn so far has been counted once the scene is shaded.
    ctx.flush_batch();
    ctx.queries.results.insert(active.id, active.counter.get());
    ctx.state_mut().occlusion = None;
    Ok(())
}

/// `glDeleteQueries` of one name: an active query ends first (as in Mesa).
pub fn delete(ctx: &mut Context, id: u32) {
    if ctx.state().occlusion.as_ref().is_some_and(|a| a.id == id) {
        ctx.flush_batch();
        ctx.state_mut().occlusion = None;
    }
    ctx.queries.results.remove(&id);
}

/// `glGetQueryiv`.
pub fn get_query(ctx: &Context, target: GLenum, pname: GLenum) -> GlResult<i64> {
    check_target(target)?;
    match pname {
        GL_QUERY_COUNTER_BITS => Ok(COUNTER_BITS),
        GL_CURRENT_QUERY => Ok(ctx.state().occlusion.as_ref().map_or(0, |a| i64::from(a.id))),
        _ => Err(GlError::InvalidEnum),
    }
}

/// `glGetQueryObject{i,ui}v`: the result or its availability.
pub fn get_object(ctx: &Context, id: u32, pname: GLenum) -> GlResult<u64> {
    let active = ctx.state().occlusion.as_ref().is_some_and(|a| a.id == id);
    let result = ctx.queries.results.get(&id).copied().filter(|_| !active);
    let Some(result) = result else {
        return Err(GlError::InvalidOperation);
    };
    match pname {
        GL_QUERY_RESULT => Ok(result),
        GL_QUERY_RESULT_AVAILABLE => Ok(1),
        _ => Err(GlError::InvalidEnum),
    }
}
