#include "doda/train/ppo.h"

#include "airspace_sim/util/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/dropout.h"
#include "doda/nn/network.h"

namespace atc::train {

UpdateStats ppo_loss_gradients(const PpoConfig& cfg, std::span<const Transition* const> chunk,
                               const nn::Matrix<float>& logits, const nn::Matrix<float>& values, double total,
                               nn::Matrix<float>& grad_logits, nn::Matrix<float>& grad_values) {
  const Eigen::Index b = static_cast<Eigen::Index>(chunk.size());
  grad_logits.setZero(nn::kActions, b);
  grad_values.setZero(1, b);
  UpdateStats s;
  for (Eigen::Index j = 0; j < b; ++j) {
    const Transition& t = *chunk[static_cast<std::size_t>(j)];
    const auto l = logits.col(j).cast<double>();
    const double m = l.maxCoeff();
    const Eigen::Vector3d e = (l.array() - m).exp().matrix();
    const double z = e.sum();
    const Eigen::Vector3d p = e / z;
    const Eigen::Vector3d logp = (l.array() - m - std::log(z)).matrix();
    const int a = index_of(t.action);

    // Clipped surrogate: -min(r A, clip(r) A); its gradient flows only
    // through the unclipped branch when that branch is the minimum.
    const double adv = t.advantage;
    const double ratio = std::exp(logp(a) - t.log_prob);
    const double clipped = std::clamp(ratio, 1.0 - cfg.clip, 1.0 + cfg.clip);
    const bool unclipped_is_min = ratio * adv <= clipped * adv;
    s.policy_loss -= std::min(ratio * adv, clipped * adv);
    s.clip_fraction += unclipped_is_min ? 0.0 : 1.0;
    s.approx_kl += t.log_prob - logp(a);
    const double g_logp = unclipped_is_min ? -ratio * adv : 0.0;  // d loss / d log pi(a)

    // Entropy bonus: loss -= c H, dH/dl_k = -p_k (log p_k + H).
    const double h = -(p.array() * logp.array()).sum();
    s.entropy += h;
    for (int k = 0; k < nn::kActions; ++k) {
      const double dlogp_dl = (k == a ? 1.0 : 0.0) - p(k);
      const double dent_dl = -p(k) * (logp(k) + h);
      grad_logits(k, j) = static_cast<float>((g_logp * dlogp_dl - cfg.entropy_coef * dent_dl) / total);
    }

    // Huber value loss.
    const double err = values(0, j) - t.return_;
    const double d = cfg.huber_delta;
    s.value_loss += std::abs(err) <= d ? 0.5 * err * err : d * (std::abs(err) - 0.5 * d);
    grad_values(0, j) = static_cast<float>(cfg.value_coef * std::clamp(err, -d, d) / total);
  }
  s.samples = b;
  return s;
}

UpdateStats ppo_update(const PpoConfig& cfg, std::span<Transition> transitions, nn::Parameters<float>& params,
                       Adam& adam, std::uint64_t seed, long update_index, int threads) {
  const std::size_t n = transitions.size();
  if (cfg.normalize_advantages && n > 1) {
    double mean = 0.0, ss = 0.0;
    for (const Transition& t : transitions) mean += t.advantage;
    mean /= static_cast<double>(n);
    for (const Transition& t : transitions) ss += (t.advantage - mean) * (t.advantage - mean);
    const double sd = std::sqrt(ss / static_cast<double>(n - 1)) + 1e-8;
    for (Transition& t : transitions) t.advantage = static_cast<float>((t.advantage - mean) / sd);
  }

  struct Worker {
    nn::StateBatch<float> batch;
    nn::ForwardCache<float> cache;
    nn::Matrix<float> mask1, mask2, grad_logits, grad_values;
    nn::Parameters<float> grads;
    UpdateStats stats;
  };
  threads = std::max(1, threads);
  std::vector<Worker> workers(static_cast<std::size_t>(threads));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});

  UpdateStats total;
  long minibatches = 0;
  for (int epoch = 0; epoch < cfg.epochs; ++epoch) {
    // Fisher-Yates shuffle from (seed, update, epoch).
    CounterRng shuffle(seed, RngPurpose::kTraining, static_cast<std::uint64_t>(update_index),
                       static_cast<std::uint64_t>(epoch));
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[shuffle.next_u64() % i]);

    for (std::size_t start = 0; start < n; start += static_cast<std::size_t>(cfg.minibatch)) {
      const std::size_t end = std::min(n, start + static_cast<std::size_t>(cfg.minibatch));
      const std::size_t size = end - start;
      if (size < static_cast<std::size_t>(cfg.minibatch) / 4 && start > 0) break;  // skip a tiny tail
      const auto run_chunk = [&](int w) {
        Worker& wk = workers[static_cast<std::size_t>(w)];
        const std::size_t lo = start + size * static_cast<std::size_t>(w) / static_cast<std::size_t>(threads);
        const std::size_t hi = start + size * static_cast<std::size_t>(w + 1) / static_cast<std::size_t>(threads);
        std::vector<const Transition*> chunk;
        wk.batch.clear();
        for (std::size_t i = lo; i < hi; ++i) {
          chunk.push_back(&transitions[order[i]]);
          wk.batch.push_back(chunk.back()->observation);
        }
        wk.grads.flat().setZero();
        wk.stats = {};
        if (chunk.empty()) return;
        // Masks keyed by (update, epoch, minibatch start, chunk).
        CounterRng mask_rng(seed, RngPurpose::kTraining, static_cast<std::uint64_t>(update_index),
                            (static_cast<std::uint64_t>(epoch) << 40) ^ (static_cast<std::uint64_t>(start) << 8) ^
                                static_cast<std::uint64_t>(w) ^ 0xD50F0000000000ULL);
        wk.mask1.resize(nn::kTrunk, wk.batch.size());
        wk.mask2.resize(nn::kTrunk, wk.batch.size());
        nn::fill_dropout_mask(mask_rng, cfg.dropout_p, wk.mask1);
        nn::fill_dropout_mask(mask_rng, cfg.dropout_p, wk.mask2);
        nn::forward(params, wk.batch, &wk.mask1, &wk.mask2, wk.cache);
        wk.stats = ppo_loss_gradients(cfg, chunk, wk.cache.logits, wk.cache.value, static_cast<double>(size),
                                      wk.grad_logits, wk.grad_values);
        nn::backward(params, wk.batch, wk.cache, wk.grad_logits, wk.grad_values, wk.grads);
      };
      // Chunk w (its own buffers, workers[w]) is the same rows whatever thread runs it.
      parallel_for(threads, threads, [&](int /*thread*/, int w) { run_chunk(w); });
      nn::Vector<float> grad = workers[0].grads.flat();
      for (int w = 1; w < threads; ++w) grad += workers[static_cast<std::size_t>(w)].grads.flat();
      const double norm = grad.cast<double>().norm();
      if (cfg.max_grad_norm > 0.0 && norm > cfg.max_grad_norm) grad *= static_cast<float>(cfg.max_grad_norm / norm);
      adam.step(params.flat(), grad);
      for (const Worker& wk : workers) {
        total.policy_loss += wk.stats.policy_loss;
        total.value_loss += wk.stats.value_loss;
        total.entropy += wk.stats.entropy;
        total.approx_kl += wk.stats.approx_kl;
        total.clip_fraction += wk.stats.clip_fraction;
        total.samples += wk.stats.samples;
      }
      total.grad_norm += norm;
      ++minibatches;
    }
  }
  const double k = std::max<long>(1, total.samples);
  total.policy_loss /= k;
  total.value_loss /= k;
  total.entropy /= k;
  total.approx_kl /= k;
  total.clip_fraction /= k;
  total.grad_norm /= std::max<long>(1, minibatches);
  return total;
}

}  // namespace atc::train
