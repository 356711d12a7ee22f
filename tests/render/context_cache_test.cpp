// Context::cached from several threads (a many-light render builds the
// columns' pipelines on one while the host evaluates its rows): one make per
// key, every caller the same object, a failed make made again; and a render
// whose pipelines were built ahead is the render built in line.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "support/gpu.h"

namespace vsl {
namespace {

TEST(ContextCache, OneMakePerKeyAcrossThreads) {
  auto ctx = test::make_test_context();
  std::atomic<int> makes{0};
  auto slow_make = [&]() -> std::shared_ptr<void> {
    makes.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // others arrive while it is made
    return std::make_shared<int>(7);
  };
  std::vector<std::shared_ptr<void>> got(6);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] { got[i] = ctx->cached("test key", slow_make); });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(makes.load(), 1);
  for (const auto& p : got) EXPECT_EQ(p.get(), got[0].get());
  EXPECT_EQ(*static_cast<int*>(got[0].get()), 7);
  // Another key is its own.
  EXPECT_NE(ctx->cached("other key", slow_make).get(), got[0].get());
  EXPECT_EQ(makes.load(), 2);
}

TEST(ContextCache, AFailedMakeIsMadeAgain) {
  auto ctx = test::make_test_context();
  EXPECT_THROW(ctx->cached("failing", []() -> std::shared_ptr<void> { throw std::runtime_error("no"); }),
               std::runtime_error);
  int makes = 0;
  auto ok = [&]() -> std::shared_ptr<void> {
    ++makes;
    return std::make_shared<int>(1);
  };
  EXPECT_NE(ctx->cached("failing", ok), nullptr);
  EXPECT_EQ(makes, 1);
}

TEST(ContextCache, PipelinesBuiltAheadRenderTheSameImage) {
  const Scene scene = load_scene("cornell-glossy");
  RenderSettings s;
  s.quiet = true;
  s.width = 24;
  s.height = 24;
  s.lights = 800;
  s.rows = 32;
  s.cols = 24;
  auto ahead_ctx = test::make_test_context();
  Renderer ahead(ahead_ctx.get(), scene);
  ahead.precompile_columns(s);
  const Image a = ahead.render(s).image;
  auto inline_ctx = test::make_test_context();
  const Image b = Renderer(inline_ctx.get(), scene).render(s).image;
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  double sum = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    worst = std::max(worst, std::abs(double(a.rgba[i]) - b.rgba[i]) / std::max(std::abs(double(b.rgba[i])), 1e-6));
    sum += a.rgba[i];
  }
  EXPECT_LT(worst, 1e-5);  // the same computation: rounding at most
  EXPECT_GT(sum, 0.0);
  EXPECT_EQ(ahead_ctx->validation_messages(), 0);
  EXPECT_EQ(inline_ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
