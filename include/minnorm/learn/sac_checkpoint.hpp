// Soft Actor-Critic's checkpoint: the records of a SacModel and SacState listed once (describe_sac)
// and walked by a writer to save and by a reader to load, so the two cannot drift apart. Names and
// order are those written before the model/state split, so older checkpoints still load.
#pragma once

#include <sstream>
#include <string>
#include <utility>

#include "minnorm/core/random.hpp"
#include "minnorm/io/checkpoint.hpp"
#include "minnorm/learn/sac_model.hpp"
#include "minnorm/learn/sac_state.hpp"

namespace minnorm {

namespace detail {
// Saving side of describe_sac: every record goes to the writer; model and state are const.
class SacRecordWriter {
 public:
  static constexpr bool loading = false;
  explicit SacRecordWriter(io::CheckpointWriter& w) : w_(w) {}
  void text(const std::string& name, const std::string& s) { w_.text(name, s); }
  template <class I>
  void integer(const std::string& name, const I& v) {
    w_.integer(name, static_cast<std::int64_t>(v));
  }
  void flag(const std::string& name, bool b) { w_.integer(name, b ? 1 : 0); }
  void real(const std::string& name, double x) { w_.matrix(name, Eigen::Matrix<double, 1, 1>::Constant(x)); }
  template <class D>
  void matrix(const std::string& name, const Eigen::DenseBase<D>& m) {
    w_.matrix(name, m);
  }
  // The first `cols` columns of `storage` (the valid part of a replay buffer).
  template <class M>
  void columns(const std::string& name, const M& storage, Eigen::Index cols) {
    w_.matrix(name, storage.leftCols(cols));
  }

 private:
  io::CheckpointWriter& w_;
};

// Loading side: each record is read back into the same variable, shapes checked by the reader.
class SacRecordReader {
 public:
  static constexpr bool loading = true;
  explicit SacRecordReader(io::CheckpointReader& r) : r_(r) {}
  void text(const std::string& name, std::string& s) { s = r_.text(name); }
  template <class I>
  void integer(const std::string& name, I& v) {
    v = static_cast<I>(r_.integer(name));
  }
  void flag(const std::string& name, bool& b) { b = r_.integer(name) != 0; }
  void real(const std::string& name, double& x) {
    Eigen::Matrix<double, 1, 1> m;
    r_.matrix(name, m);
    x = m(0);
  }
  template <class M>
  void matrix(const std::string& name, M& m) {
    r_.matrix(name, m);
  }
  // Into the first `cols` columns of `storage`; the record must have storage's rows and `cols` columns.
  template <class M>
  void columns(const std::string& name, M& storage, Eigen::Index cols) {
    M tmp;
    r_.matrix(name, tmp, true);
    if (tmp.rows() != storage.rows() || tmp.cols() != cols)
      r_.fail("record '", name, "' is ", tmp.rows(), "x", tmp.cols(), ", expected ", storage.rows(), "x", cols);
    storage.leftCols(cols) = tmp;
  }
  template <class... A>
  [[noreturn]] void fail(A&&... parts) const {
    r_.fail(std::forward<A>(parts)...);
  }

 private:
  io::CheckpointReader& r_;
};

template <class V, class Adam>
void describe_adam(V& v, const std::string& name, Adam& a) {
  v.matrix(name + ".m", a.m());
  v.matrix(name + ".v", a.v());
  v.integer(name + ".t", a.t());
}
}  // namespace detail

// The one list of SAC's checkpoint records, in file order. V is detail::SacRecordWriter (Model and State
// const) or detail::SacRecordReader; the checks a load needs sit next to the records they check. Saving
// writes with_replay and rng_text; loading reads them. Without replay contents a load empties the buffer.
template <class V, class Model, class State, class Text>
void describe_sac(V& v, Model& model, State& state, bool& with_replay, Text& rng_text) {
  using VecS = typename std::remove_cvref_t<Model>::VecS;
  const int n = model.obs_dim(), m = model.act_dim();
  std::string learner = "sac";
  v.text("learner", learner);
  if constexpr (V::loading)
    if (learner != "sac") v.fail("not a SAC checkpoint");
  long long saved_n = n, saved_m = m;
  v.integer("obs_dim", saved_n);
  v.integer("act_dim", saved_m);
  if constexpr (V::loading)
    if (saved_n != n || saved_m != m)
      v.fail("saved for obs_dim ", saved_n, ", act_dim ", saved_m, "; this learner has ", n, ", ", m);
  v.matrix("actor", model.actor.net().params());
  v.matrix("q1", model.q1.params());
  v.matrix("q2", model.q2.params());
  v.matrix("q1_target", model.q1_target.params());
  v.matrix("q2_target", model.q2_target.params());
  v.matrix("log_alpha", model.log_alpha);
  detail::describe_adam(v, "actor_adam", state.actor_opt);
  detail::describe_adam(v, "q1_adam", state.q1_opt);
  detail::describe_adam(v, "q2_adam", state.q2_opt);
  detail::describe_adam(v, "alpha_adam", state.alpha_opt);
  v.integer("updates", state.updates);
  v.integer("env_steps", state.env_steps);
  auto& cur = state.cursor;
  v.flag("cursor.need_reset", cur.need_reset);
  // The cursor's observation means nothing before a reset (and may be unset then): zeros in the file.
  if constexpr (V::loading) {
    cur.obs.resize(n);
    v.matrix("cursor.obs", cur.obs);
  } else {
    v.matrix("cursor.obs", cur.need_reset ? VecS(VecS::Zero(n)) : cur.obs);
  }
  v.real("cursor.return", cur.episode_return);
  v.integer("cursor.length", cur.episode_length);
  v.integer("cursor.episodes", cur.episodes);
  auto& rb = state.replay;
  v.flag("replay.stored", with_replay);
  if (with_replay) {
    Eigen::Index k = rb.size(), head = rb.head();
    v.integer("replay.size", k);
    v.integer("replay.head", head);
    if constexpr (V::loading)
      if (k < 0 || k > rb.capacity()) v.fail("replay holds ", k, " transitions, capacity here is ", rb.capacity());
    v.columns("replay.obs", rb.obs_storage(), k);
    v.columns("replay.action", rb.action_storage(), k);
    v.columns("replay.next_obs", rb.next_obs_storage(), k);
    v.columns("replay.reward", rb.reward_storage(), k);
    v.columns("replay.terminated", rb.terminated_storage(), k);
    if constexpr (V::loading) rb.set_cursor(k, k == rb.capacity() ? head : k);
  } else if constexpr (V::loading) {
    rb.set_cursor(0, 0);
  }
  v.text("rng", rng_text);  // the caller's generator (text), may be empty
}

// Whole learner state into w: networks, targets, Adam moments, temperature, counters, episode cursor,
// optionally the replay contents, and rng_state (the caller's generator as text, may be empty).
template <class Scalar>
void save_sac(io::CheckpointWriter& w, const SacModel<Scalar>& model, const SacState<Scalar>& state, bool with_replay,
              const std::string& rng_state = "") {
  detail::SacRecordWriter v(w);
  describe_sac(v, model, state, with_replay, rng_state);
}

// Loads into a model and state built with the same configuration (shapes are checked record by record);
// returns the generator text stored last, for the caller to parse or ignore.
template <class Scalar>
std::string load_sac(io::CheckpointReader& r, SacModel<Scalar>& model, SacState<Scalar>& state) {
  detail::SacRecordReader v(r);
  bool with_replay = false;
  std::string rng_text;
  describe_sac(v, model, state, with_replay, rng_text);
  return rng_text;
}

// One file per checkpoint: the learner and (optionally) the training generator, so a resumed run
// draws the same numbers as an uninterrupted one.
template <class Scalar>
void save_sac_checkpoint(const std::string& path, const SacModel<Scalar>& model, const SacState<Scalar>& state,
                         const Rng* rng, bool with_replay = true) {
  io::CheckpointWriter w;
  std::string rng_text;
  if (rng) {
    std::ostringstream os;
    os << *rng;
    rng_text = os.str();
  }
  save_sac(w, model, state, with_replay, rng_text);
  w.save(path);
}

// rng == nullptr: the stored generator (if any) is not restored.
template <class Scalar>
void load_sac_checkpoint(const std::string& path, SacModel<Scalar>& model, SacState<Scalar>& state, Rng* rng) {
  io::CheckpointReader r(path);
  const std::string rng_text = load_sac(r, model, state);
  if (rng) {
    if (rng_text.empty()) r.fail("no generator state stored");
    std::istringstream is(rng_text);
    is >> *rng;
    if (!is) r.fail("generator state does not parse");
  }
  if (!r.at_end()) r.fail("trailing records after the generator state");
}

// The actor alone, for a controller (no critics, optimizer moments or replay buffer are built): the learner
// name, shapes (against c) and actor record, the first of describe_sac's records, read from r's position; what
// follows them is left unread.
template <class Scalar>
SquashedGaussianPolicy<Scalar> load_sac_actor(io::CheckpointReader& r, const SacConfig& c) {
  if (r.text("learner") != "sac") r.fail("not a SAC checkpoint");
  const auto n = r.integer("obs_dim"), m = r.integer("act_dim");
  if (n != c.obs_dim || m != c.act_dim)
    r.fail("saved for obs_dim ", n, ", act_dim ", m, "; this controller has ", c.obs_dim, ", ", c.act_dim);
  SquashedGaussianPolicy<Scalar> a(sac_actor_config(c));
  r.matrix("actor", a.net().params());
  return a;
}

// The same from a file, whose checksum is checked on open.
template <class Scalar>
SquashedGaussianPolicy<Scalar> load_sac_actor(const std::string& path, const SacConfig& c) {
  io::CheckpointReader r(path);
  return load_sac_actor<Scalar>(r, c);
}

}  // namespace minnorm
