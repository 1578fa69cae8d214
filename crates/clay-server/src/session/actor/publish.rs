//! Publications for viewers: the state cut between slices, at most
//! [`MAX_PUBLISH_HZ`] a second while viewers watch, copying only the bands
//! that changed since the last one.

use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Instant;

use super::Actor;
use crate::session::frozen::Frozen;
use crate::session::values::{Published, now_us, tool_positions};

impl Actor {
    pub(super) fn publish(&mut self) {
        let version = self.shared.acked.load(Ordering::Acquire);
        let step = self.engine.step_index();
        let unchanged = {
            let last = self.frames.borrow();
            last.version == version && last.step == step && !self.changed_since_publish && last.seq > 0
        };
        if unchanged {
            // Nothing to show that the last one does not (several viewers
            // asking after the same ack): its subscribers are told again.
            self.frames.send_modify(|_| {});
            return;
        }
        self.publications += 1;
        self.last_publish = Some(Instant::now());
        // Copy on write: only the bands of layers that changed since the
        // last publication are copied; a session that went back in time
        // (undo, a taken-back batch) is captured whole.
        let lattice = {
            let last = self.frames.borrow();
            match self.published_step {
                Some(since) if since <= step && !self.rewound => {
                    last.lattice.update(self.engine.lattice(), &self.engine.changed_since(since), self.publications)
                }
                _ => Frozen::capture(self.engine.lattice(), self.publications),
            }
        };
        self.published_step = Some(step);
        self.rewound = false;
        self.changed_since_publish = false;
        let _ = self.frames.send(Arc::new(Published {
            seq: self.publications,
            version,
            step,
            state: self.run.state,
            total_mass: self.total_mass,
            lattice,
            tools: tool_positions(self.engine.scene()),
            published_us: now_us(),
        }));
    }
}
