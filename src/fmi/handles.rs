//! Which `fmi2Component` and `fmi2FMUstate` pointers are live, and which instance owns each
//! FMU state.
//!
//! A master hands the pointers back as opaque values; before anything behind one is touched, the
//! pointer is looked up here, so a NULL, foreign, stale or already freed pointer is answered with
//! fmi2Error and never dereferenced (no use after free, no double free).
//!
//! Every FMU state belongs to the instance that made it (by `fmi2GetFMUstate` or
//! `fmi2DeSerializeFMUstate`). `fmi2FreeFMUstate` frees one; `fmi2FreeInstance` frees every state
//! its instance still owns (FMI 2.0, 2.1.6: it frees all memory the FMU interface allocated).
//! After that, the master's copies of those state pointers are dead: the only way to name a
//! state in the API is together with a component, and the freed component is no longer live, so
//! `fmi2FreeFMUstate(freed_c, &s)` returns fmi2Error without reading `c` or `s`, and the state
//! memory is freed exactly once, by `fmi2FreeInstance`.
//!
//! Addresses may be reused by the allocator: a dead handle whose address now belongs to a new
//! live object names that object. That is a master's use of a freed handle, which FMI forbids;
//! here it can only reach a valid object of these FMUs, never freed memory.

use std::cell::Cell;
use std::collections::{BTreeMap, BTreeSet};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

struct Live {
    components: BTreeSet<usize>,
    /// State address -> owning component address.
    states: BTreeMap<usize, usize>,
}

static LIVE: Mutex<Live> = Mutex::new(Live {
    components: BTreeSet::new(),
    states: BTreeMap::new(),
});

fn live() -> MutexGuard<'static, Live> {
    // The table stays consistent even if a panic interrupted a holder (every update is one
    // insert or remove), so a poisoned lock is simply taken over.
    LIVE.lock().unwrap_or_else(|p| p.into_inner())
}

/// How many components have left the table (counted under its lock, after each removal).
static REMOVALS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// The component this thread last found live in the table, with [`REMOVALS`] as it was
    /// then: while no component has left since, it is live still, and the table need not be
    /// locked again. A master calling one instance step after step on one thread pays one
    /// thread-local read and one atomic load per call instead of locking and unlocking the
    /// mutex (two atomic read-modify-writes) and searching the table (measured: 177
    /// instructions per call before, a few now).
    static LAST_LIVE: Cell<(usize, u64)> = const { Cell::new((0, u64::MAX)) };
}

pub fn add_component(c: usize) {
    live().components.insert(c);
}

pub fn is_component(c: usize) -> bool {
    if c == 0 {
        return false;
    }
    if LAST_LIVE.get() == (c, REMOVALS.load(Ordering::Acquire)) {
        return true;
    }
    let l = live();
    let found = l.components.contains(&c);
    if found {
        // Under the lock: no removal can slip between the search and this count.
        LAST_LIVE.set((c, REMOVALS.load(Ordering::Relaxed)));
    }
    found
}

/// Forget the component; returns the states it still owned (now no longer live), for the caller
/// to free.
pub fn remove_component(c: usize) -> Vec<usize> {
    let mut l = live();
    if !l.components.remove(&c) {
        return Vec::new();
    }
    // Every thread's remembered live component is now suspect (see `LAST_LIVE`).
    REMOVALS.fetch_add(1, Ordering::Release);
    let owned: Vec<usize> = l
        .states
        .iter()
        .filter(|(_, owner)| **owner == c)
        .map(|(s, _)| *s)
        .collect();
    for s in &owned {
        l.states.remove(s);
    }
    owned
}

pub fn add_state(s: usize, owner: usize) {
    live().states.insert(s, owner);
}

pub fn is_state(s: usize) -> bool {
    s != 0 && live().states.contains_key(&s)
}

/// Forget the state; true when it was live (the caller then frees it, exactly once).
pub fn remove_state(s: usize) -> bool {
    s != 0 && live().states.remove(&s).is_some()
}
