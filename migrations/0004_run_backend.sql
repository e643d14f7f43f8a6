-- 0004: the backend a run needs and the resources it asks for (issue 13).
-- The queue hands a run only to a worker that offered its backend with its
-- model and at least `ranks` ranks (server/queue/job_queue.cc). Rows written
-- before this migration were all built-in engine runs on one rank.
ALTER TABLE runs ADD COLUMN backend TEXT NOT NULL DEFAULT 'builtin';
ALTER TABLE runs ADD COLUMN mesh TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN ranks INTEGER NOT NULL DEFAULT 1;
