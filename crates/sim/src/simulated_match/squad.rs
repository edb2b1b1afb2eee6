//! The robots of a match and the threads that step them. A motion frame is a few microseconds
//! of work a robot, so the robots are shared out once, in groups (robot `i` of `n` in group
//! `i % n`), and each group is stepped by the same thread every frame: this thread steps the
//! first, a worker thread each other. A group travels to its worker and back over channels, and
//! a thread waiting for the next frame or for a result spins a little before it sleeps, so that
//! a frame costs two hand-overs rather than a pool's wake-up. Each robot has its own random
//! stream and the steps are put back in the robots' order, so the match is the same on any
//! number of threads.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::thread::JoinHandle;

use cmpack_behavior::GameState;
use cmpack_field::Field;

use crate::SimError;
use crate::simulated_match::player::{FieldTruth, MatchPlayer, PlayerStep};

/// How many times a waiting thread looks for its message before it sleeps (some tens of
/// microseconds: longer than the loop's own work between two hand-overs).
const SPINS_BEFORE_SLEEP: u32 = 4_096;

/// What every robot's step of one motion frame needs.
#[derive(Debug, Clone)]
pub(crate) struct FrameInputs {
    /// Match time, seconds.
    pub now: f64,
    /// True on the camera's frames.
    pub camera_frame: bool,
    /// The ball and the robots.
    pub truth: FieldTruth,
    /// The referee's game state.
    pub state: GameState,
    /// Each robot, in the setup's order: true while it is penalised.
    pub penalised: Vec<bool>,
}

/// A group's robots sent to be stepped.
struct Job {
    players: Vec<MatchPlayer>,
    inputs: Arc<FrameInputs>,
}

/// A group's robots back from a step, with what each gave.
struct Done {
    players: Vec<MatchPlayer>,
    steps: Vec<Result<PlayerStep, SimError>>,
}

/// A thread stepping one group.
struct Worker {
    jobs: Option<Sender<Job>>,
    done: Receiver<Done>,
    thread: Option<JoinHandle<()>>,
}

impl Worker {
    /// A worker whose channel has closed has panicked: its panic goes on here.
    fn stopped(&mut self) -> ! {
        match self.thread.take().map(JoinHandle::join) {
            Some(Err(panic)) => std::panic::resume_unwind(panic),
            _ => panic!("a robots' worker thread stopped without a panic"),
        }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        // Closing the job channel ends the worker's loop.
        self.jobs = None;
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The robots, in groups, and the workers for every group but the first.
pub(crate) struct Squad {
    groups: Vec<Vec<MatchPlayer>>,
    workers: Vec<Worker>,
}

impl Squad {
    /// The robots, all stepped on the calling thread.
    pub fn new(players: Vec<MatchPlayer>) -> Self {
        Self { groups: vec![players], workers: Vec::new() }
    }

    /// How many robots.
    pub fn len(&self) -> usize {
        self.groups.iter().map(Vec::len).sum()
    }

    /// Robot `index` in the setup's order.
    pub fn get(&self, index: usize) -> &MatchPlayer {
        let groups = self.groups.len();
        &self.groups[index % groups][index / groups]
    }

    /// Robot `index` in the setup's order, to change.
    pub fn get_mut(&mut self, index: usize) -> &mut MatchPlayer {
        let groups = self.groups.len();
        &mut self.groups[index % groups][index / groups]
    }

    /// The robots in the setup's order.
    pub fn iter(&self) -> impl Iterator<Item = &MatchPlayer> {
        (0..self.len()).map(|index| self.get(index))
    }

    /// Shares the robots among `threads` threads (at least one, at most one a robot): this one
    /// and `threads - 1` workers, each with its own copy of `field`.
    pub fn set_threads(&mut self, threads: usize, field: &Field) -> std::io::Result<()> {
        let count = self.len();
        let threads = threads.clamp(1, count.max(1));
        self.workers.clear();
        let old_groups = self.groups.len();
        let mut in_order: Vec<Option<MatchPlayer>> = (0..count).map(|_| None).collect();
        for (group, players) in std::mem::take(&mut self.groups).into_iter().enumerate() {
            for (slot, player) in players.into_iter().enumerate() {
                in_order[slot * old_groups + group] = Some(player);
            }
        }
        self.groups = (0..threads).map(|_| Vec::new()).collect();
        for (index, player) in in_order.into_iter().flatten().enumerate() {
            self.groups[index % threads].push(player);
        }
        for group in 1..threads {
            let (jobs, job_queue) = channel();
            let (done_queue, done) = channel();
            let field = field.clone();
            let thread = std::thread::Builder::new()
                .name(format!("robots {group} of {threads}"))
                .spawn(move || serve(&job_queue, &done_queue, group, threads, &field))?;
            self.workers.push(Worker { jobs: Some(jobs), done, thread: Some(thread) });
        }
        Ok(())
    }

    /// Steps every robot through one motion frame; their steps in the setup's order, or the first
    /// robot's error in that order.
    pub fn step(&mut self, inputs: FrameInputs, field: &Field) -> Result<Vec<PlayerStep>, SimError> {
        let inputs = Arc::new(inputs);
        let groups = self.groups.len();
        for (worker, players) in self.workers.iter_mut().zip(&mut self.groups[1..]) {
            let job = Job { players: std::mem::take(players), inputs: Arc::clone(&inputs) };
            if worker.jobs.as_ref().is_none_or(|jobs| jobs.send(job).is_err()) {
                worker.stopped();
            }
        }
        let mut steps_by_group = vec![step_group(&mut self.groups[0], 0, groups, &inputs, field)];
        for (index, worker) in self.workers.iter_mut().enumerate() {
            let Some(done) = receive(&worker.done) else { worker.stopped() };
            self.groups[index + 1] = done.players;
            steps_by_group.push(done.steps);
        }
        let mut by_group: Vec<_> = steps_by_group.into_iter().map(Vec::into_iter).collect();
        (0..self.len()).map(|index| by_group[index % groups].next().expect("a step for every robot")).collect()
    }
}

/// A worker's loop: steps group `group` of `groups` each time it comes, until the channel closes.
fn serve(jobs: &Receiver<Job>, done: &Sender<Done>, group: usize, groups: usize, field: &Field) {
    while let Some(Job { mut players, inputs }) = receive(jobs) {
        let steps = step_group(&mut players, group, groups, &inputs, field);
        if done.send(Done { players, steps }).is_err() {
            return;
        }
    }
}

/// Steps the robots of group `group` of `groups`.
fn step_group(
    players: &mut [MatchPlayer],
    group: usize,
    groups: usize,
    inputs: &FrameInputs,
    field: &Field,
) -> Vec<Result<PlayerStep, SimError>> {
    players
        .iter_mut()
        .enumerate()
        .map(|(slot, player)| {
            let penalised = inputs.penalised[slot * groups + group];
            player.step(inputs.now, inputs.camera_frame, &inputs.truth, inputs.state, penalised, field)
        })
        .collect()
}

/// The next message, spinning before sleeping; `None` once the sender has gone.
fn receive<T>(from: &Receiver<T>) -> Option<T> {
    for _ in 0..SPINS_BEFORE_SLEEP {
        match from.try_recv() {
            Ok(message) => return Some(message),
            Err(TryRecvError::Disconnected) => return None,
            Err(TryRecvError::Empty) => std::hint::spin_loop(),
        }
    }
    from.recv().ok()
}
