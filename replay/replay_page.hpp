#pragma once
// The replay page: one self-contained HTML file that plays a trace back in a browser, offline.
//
//   const gnp::sim::trace_document t = gnp::sim::read_trace_file("trace.json");
//   gnp::replay::write_replay_html(t, "replay.html");
//
// The page (template in replay/page/, compiled in) holds its CSS, its script and the episode
// data inline, and its Content-Security-Policy forbids every load, so it works from a file with
// no network. It draws the field to scale (walls, corner triangles, goals, the band of
// `episode.close_wall_m` along the walls where a step counts as close to a wall), the robot as
// a square with its heading, the ball, the last 4 s of both paths, and under the field the
// distance to the ball and to the nearest wall per step; it plays, pauses, steps, changes speed
// and scrubs along a timeline, and shows the episode's metrics so far and in total, the command
// of each step and the controller's `action` when the trace has one. For a trace whose
// `controller.graph` is a GNP graph (evo::structure_json) it draws the graph
// (replay/graph_layout.hpp), highlights the node executing in each step (the last of the
// step's `nodes`; the other nodes of the step and the edges taken are marked too) and lists
// the share of steps so far that each processing node drove (the last processing node a step
// ran; a step that runs none repeats the command before it).
//
// Page data (the JSON block #gnp-replay-data): title, subtitle, source, dt_s, world
// {field_width_m, field_height_m, corner_size_m, goal_width_m, robot_size_m, ball_radius_m,
// close_wall_m}, graph (null, or {width, height, nodes: [{index, type, lines, x, y, w, h}],
// edges: [{from, to, d, label?, lx, ly}]}), episodes: [{index, x, y, h, bx, by, bd, wd, wc (robot
// pose m/deg, ball position, ball distance, wall distance, body clearance), ev (event bits:
// 1 reached, 2 respawned, 4 wall contact, 8 ball contact, 16 ball bounce, 32 goal, 64 end), cm
// (0 none, 1 steer, 2 wheels), c1, c2 (speed and steering, or left and right), nodes (per
// record, or null), act (index into acts per record, -1 for none, or null), acts, metrics}], one
// value per record. Positions keep 10 um, angles 0.001 degree.
//
// The page opens at `#step=K&episode=E` when the URL says so, and plays from there unless it
// says `paused` (`file.html#step=600&paused`).

#include <filesystem>
#include <string>

#include "sim/trace_reader.hpp"

namespace gnp::replay {

/// The page for a trace; throws `gnp::input_error` at `controller.graph...` for a graph that is
/// not a GNP graph, or at `records...nodes` for a node the graph does not have.
std::string replay_html(const sim::trace_document& trace);

/// Writes replay_html(trace) to `out` (parent directories must exist); throws
/// `gnp::input_error` naming `out` when it cannot be written.
void write_replay_html(const sim::trace_document& trace, const std::filesystem::path& out);

}  // namespace gnp::replay
