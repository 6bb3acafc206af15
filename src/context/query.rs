//! Occlusion queries (GL 1.5, 4.1.7): query objects and the sample counter of the active one.
//! The fragment pipeline gains a counting stage only while a query is active; the count is
//! final once the bins drawn so far are rasterized, which reading the result forces.

use super::Context;
use crate::gl::*;
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// A query object: its sample counter, kept after glEndQuery for the result.
#[derive(Clone, Debug, Default)]
pub struct Query {
    pub counter: Arc<AtomicU64>,
}

#[derive(Clone, Debug, Default)]
pub struct QueryState {
    /// Names from glGenQueries; those that have been begun have an object.
    pub names: std::collections::BTreeSet<GLuint>,
    pub objects: HashMap<GLuint, Query>,
    next_name: GLuint,
    /// The active GL_SAMPLES_PASSED query: its name and counter.
    pub active: Option<(GLuint, Arc<AtomicU64>)>,
}

impl QueryState {
    /// n unused names.
    pub fn gen(&mut self, n: usize) -> Vec<GLuint> {
        let objects = &self.objects;
        super::gen_names(&mut self.names, &mut self.next_name, n, |k| objects.contains_key(&k))
    }
}

impl Context {
    /// glBeginQuery(GL_SAMPLES_PASSED, id).
    pub fn begin_query(&mut self, target: GLenum, id: GLuint) {
        if target != GL_SAMPLES_PASSED {
            return self.set_error(GL_INVALID_ENUM);
        }
        if id == 0 || self.queries.active.is_some() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let q = self.queries.objects.entry(id).or_default();
        q.counter = Arc::new(AtomicU64::new(0));
        let c = q.counter.clone();
        self.queries.names.insert(id);
        self.queries.active = Some((id, c));
        self.invalidate();
    }

    /// glEndQuery.
    pub fn end_query(&mut self, target: GLenum) {
        if target != GL_SAMPLES_PASSED {
            return self.set_error(GL_INVALID_ENUM);
        }
        if self.queries.active.take().is_none() {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.invalidate();
    }

    /// glDeleteQueries: deleting the active query ends it.
    pub fn delete_queries(&mut self, ids: &[GLuint]) {
        for &id in ids {
            if self.queries.active.as_ref().is_some_and(|(a, _)| *a == id) {
                self.queries.active = None;
                self.invalidate();
            }
            self.queries.objects.remove(&id);
            self.queries.names.remove(&id);
        }
    }

    /// GL_QUERY_RESULT / GL_QUERY_RESULT_AVAILABLE of query `id`, or the error.
    pub fn query_object(&mut self, id: GLuint, pname: GLenum) -> Result<u64, GLenum> {
        if !matches!(pname, GL_QUERY_RESULT | GL_QUERY_RESULT_AVAILABLE) {
            return Err(GL_INVALID_ENUM);
        }
        let Some(q) = self.queries.objects.get(&id).cloned() else { return Err(GL_INVALID_OPERATION) };
        if self.queries.active.as_ref().is_some_and(|(a, _)| *a == id) {
            return Err(GL_INVALID_OPERATION);
        }
        // The count is complete once everything binned so far is rasterized.
        self.flush_raster();
        Ok(match pname {
            GL_QUERY_RESULT => q.counter.load(Ordering::Relaxed),
            _ => 1,
        })
    }
}
