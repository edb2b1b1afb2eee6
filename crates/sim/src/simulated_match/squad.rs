//! The robots of a match and the threads that step them. Every motion frame each robot is
//! stepped once, by whichever thread is free: the robots wait in one shared batch, and this
//! thread and the workers take them from it. On camera frames they are taken one at a time, the
//! dearest first (by what each one's last camera frame cost), so that a frame ends when its work
//! does rather than when the slower of two fixed shares does (rendering costs one robot twice
//! what it costs another when a scrum fills its view); on the other frames, a few microseconds
//! of work a robot, each thread takes an equal share at once, in the robots' order. The workers
//! live as long as the squad, and a thread waiting for the next frame or for the last robots
//! spins a little before it sleeps. Each robot has its own random stream and the
//! steps are put back in the robots' order, so the match is the same on any number of threads.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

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

/// A robot waiting to be stepped: its index in the setup's order and the robot.
type Waiting = (usize, Box<MatchPlayer>);

/// One frame's robots still to be stepped, the next at the end, and how many a thread takes at once.
#[derive(Default)]
struct Batch {
    inputs: Option<Arc<FrameInputs>>,
    waiting: Vec<Waiting>,
    share: usize,
}

/// The batch the threads take robots from.
#[derive(Default)]
struct SharedBatch(Mutex<Batch>);

impl SharedBatch {
    /// Puts a frame's robots up, as `fill` lists them (the last to be taken first), `share` at a time.
    fn offer(&self, inputs: Arc<FrameInputs>, share: usize, fill: impl FnOnce(&mut Vec<Waiting>)) {
        let mut batch = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        batch.waiting.clear();
        fill(&mut batch.waiting);
        (batch.inputs, batch.share) = (Some(inputs), share.max(1));
    }

    /// Moves the next robots to step into `taken` (the next first) and gives their frame's
    /// inputs, if any robot is left.
    fn take_into(&self, taken: &mut Vec<Waiting>) -> Option<Arc<FrameInputs>> {
        let mut batch = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if batch.waiting.is_empty() {
            return None;
        }
        for _ in 0..batch.share {
            let Some(robot) = batch.waiting.pop() else { break };
            taken.push(robot);
        }
        batch.inputs.clone()
    }
}

/// A robot back from its step.
struct Stepped {
    index: usize,
    player: Box<MatchPlayer>,
    step: Result<PlayerStep, SimError>,
    /// What the step cost, on camera frames (zero on the others, which are not timed).
    cost: Duration,
}

/// What a worker sends back.
enum Report {
    Stepped(Stepped),
    /// A robot's step panicked on the worker (the robot is lost with it).
    Panicked(Box<dyn Any + Send>),
}

/// Steps one robot through the frame of `inputs`, timing it on camera frames.
fn step_one(inputs: &FrameInputs, (index, mut player): Waiting, field: &Field) -> Stepped {
    let started = inputs.camera_frame.then(Instant::now);
    let penalised = inputs.penalised[index];
    let step = player.step(inputs.now, inputs.camera_frame, &inputs.truth, inputs.state, penalised, field);
    Stepped { index, player, step, cost: started.map_or(Duration::ZERO, |started| started.elapsed()) }
}

/// The robots and the workers that help step them.
pub(crate) struct Squad {
    /// The robots in the setup's order.
    players: Vec<Box<MatchPlayer>>,
    /// What each robot's step of the last camera frame cost.
    camera_costs: Vec<Duration>,
    batch: Arc<SharedBatch>,
    /// One wake-up channel a worker; closing them ends the workers.
    wake: Vec<Sender<()>>,
    reports: Option<Receiver<Report>>,
    threads: Vec<JoinHandle<()>>,
    /// This thread's robots taken from the batch, and every robot back from its step by its
    /// index: kept from frame to frame so that a frame allocates little.
    taken: Vec<Waiting>,
    stepped: Vec<Option<Stepped>>,
}

impl Squad {
    /// The robots, all stepped on the calling thread.
    pub fn new(players: Vec<MatchPlayer>) -> Self {
        let count = players.len();
        Self {
            players: players.into_iter().map(Box::new).collect(),
            camera_costs: vec![Duration::ZERO; count],
            batch: Arc::default(),
            wake: Vec::new(),
            reports: None,
            threads: Vec::new(),
            taken: Vec::with_capacity(count),
            stepped: (0..count).map(|_| None).collect(),
        }
    }

    /// How many robots.
    pub fn len(&self) -> usize {
        self.players.len()
    }

    /// Robot `index` in the setup's order.
    pub fn get(&self, index: usize) -> &MatchPlayer {
        &self.players[index]
    }

    /// Robot `index` in the setup's order, to change.
    pub fn get_mut(&mut self, index: usize) -> &mut MatchPlayer {
        &mut self.players[index]
    }

    /// The robots in the setup's order.
    pub fn iter(&self) -> impl Iterator<Item = &MatchPlayer> {
        self.players.iter().map(|player| &**player)
    }

    /// Steps the robots on `threads` threads (at least one, at most one a robot): this one and
    /// `threads - 1` workers, each with its own copy of `field`.
    pub fn set_threads(&mut self, threads: usize, field: &Field) -> std::io::Result<()> {
        self.stop_workers();
        let threads = threads.clamp(1, self.len().max(1));
        if threads == 1 {
            return Ok(());
        }
        let (report, reports) = channel();
        for worker in 1..threads {
            let (wake, woken) = channel();
            let (batch, report, field) = (Arc::clone(&self.batch), report.clone(), field.clone());
            let thread = std::thread::Builder::new()
                .name(format!("robots {worker} of {threads}"))
                .spawn(move || serve(&woken, &batch, &report, &field))?;
            self.wake.push(wake);
            self.threads.push(thread);
        }
        self.reports = Some(reports);
        Ok(())
    }

    /// Steps every robot through one motion frame; their steps in the setup's order, or the first
    /// robot's error in that order.
    pub fn step(&mut self, inputs: FrameInputs, field: &Field) -> Result<Vec<PlayerStep>, SimError> {
        let count = self.len();
        let camera_frame = inputs.camera_frame;
        let inputs = Arc::new(inputs);
        let stepped = &mut self.stepped;
        let mut keep = |done: Stepped| {
            let index = done.index;
            stepped[index] = Some(done);
        };
        match &self.reports {
            None => self.players.drain(..).enumerate().for_each(|robot| keep(step_one(&inputs, robot, field))),
            Some(reports) => {
                let players = &mut self.players;
                let costs = &self.camera_costs;
                if camera_frame {
                    // One at a time, the dearest last (to be taken first); ties in the robots' order.
                    self.batch.offer(Arc::clone(&inputs), 1, |waiting| {
                        waiting.extend(players.drain(..).enumerate());
                        waiting.sort_by(|(a, _), (b, _)| costs[*a].cmp(&costs[*b]).then(b.cmp(a)));
                    });
                } else {
                    // An equal share each, in the robots' order.
                    let share = count.div_ceil(self.wake.len() + 1);
                    self.batch.offer(Arc::clone(&inputs), share, |waiting| {
                        waiting.extend(players.drain(..).enumerate().rev());
                    });
                }
                for wake in &self.wake {
                    // A worker that has gone has panicked: its report says so below.
                    let _ = wake.send(());
                }
                let mut back = 0;
                while let Some(inputs) = self.batch.take_into(&mut self.taken) {
                    back += self.taken.len();
                    self.taken.drain(..).for_each(|robot| keep(step_one(&inputs, robot, field)));
                }
                while back < count {
                    match receive(reports) {
                        Some(Report::Stepped(done)) => {
                            keep(done);
                            back += 1;
                        }
                        Some(Report::Panicked(panic)) => std::panic::resume_unwind(panic),
                        None => panic!("the robots' workers stopped without a panic"),
                    }
                }
            }
        }
        let mut steps = Vec::with_capacity(count);
        let mut first_error = None;
        for done in self.stepped.iter_mut().map(|done| done.take().expect("every robot comes back")) {
            if camera_frame {
                self.camera_costs[done.index] = done.cost;
            }
            self.players.push(done.player);
            match done.step {
                Ok(step) => steps.push(step),
                Err(error) => {
                    first_error.get_or_insert(error);
                }
            }
        }
        first_error.map_or(Ok(steps), Err)
    }

    /// Ends the workers, if any, and waits for them.
    fn stop_workers(&mut self) {
        self.wake.clear();
        self.reports = None;
        for thread in self.threads.drain(..) {
            let _ = thread.join();
        }
    }
}

impl Drop for Squad {
    fn drop(&mut self) {
        self.stop_workers();
    }
}

/// A worker's loop: each time it is woken, steps robots from the batch until none is left; ends
/// when its wake-up channel or the report channel closes, or a step panics (after reporting it).
fn serve(woken: &Receiver<()>, batch: &SharedBatch, report: &Sender<Report>, field: &Field) {
    let mut taken = Vec::new();
    while receive(woken).is_some() {
        while let Some(inputs) = batch.take_into(&mut taken) {
            for robot in taken.drain(..) {
                let outcome = match catch_unwind(AssertUnwindSafe(|| step_one(&inputs, robot, field))) {
                    Ok(done) => Report::Stepped(done),
                    Err(panic) => {
                        let _ = report.send(Report::Panicked(panic));
                        return;
                    }
                };
                if report.send(outcome).is_err() {
                    return;
                }
            }
        }
    }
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
