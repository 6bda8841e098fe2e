# The README's two commands live here. Each installs what it needs from Debian's archive
# (only the packages that are missing), configures a Release build in build/, and runs.
BUILD    ?= build
JOBS     ?= $(shell nproc 2>/dev/null || echo 2)
PACKAGES := cmake g++ make libgtest-dev libbenchmark-dev libsdl2-dev libstb-dev \
            nlohmann-json3-dev libcli11-dev libbox2d-dev xvfb xauth clang libgmp-dev
CMAKE_FLAGS ?=
ifeq ($(CI),true)
CMAKE_FLAGS += -DUMIROPE_WERROR=ON
endif

FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev
ASAN_BUILD   ?= build-asan

.PHONY: demo test test-slow build deps bench clean fuzz fuzz-deps sanitize pictures ci format format-check

deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/bin/umirope compare --png out/compare.png
	@if [ -n "$${DISPLAY:-}" ] && $(BUILD)/bin/umirope-demo; then :; else \
	  echo; echo "no window (no display, or it would not open): drawing each scene and each level's replay instead"; \
	  tools/pictures out $(BUILD)/bin; \
	fi

# The README's pictures (docs/scene_*.png, docs/wrap_playground.gif), drawn headless.
pictures: build
	LEVEL_GIFS=1 tools/pictures docs $(BUILD)/bin

# The default suite leaves out the tests labelled `slow` (the long stress and property sweeps);
# `make test-slow` runs those alone.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE slow

test-slow: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L slow

bench: build
	$(BUILD)/bin/umirope-bench

# libFuzzer targets for every reader (fuzz/), built with clang in their own tree; each runs for
# FUZZ_SECONDS from the seed corpus in fuzz/corpus/. A crash fails the run (input in
# $(FUZZ_BUILD)/crashes/).
fuzz-deps:
	@$(MAKE) --no-print-directory deps PACKAGES="$(FUZZ_PACKAGES)"

fuzz: deps fuzz-deps
	CXX=clang++-14 cmake -S fuzz -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(FUZZ_BUILD) -j $(JOBS)
	fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(JOBS)

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, at -O1 (ASan's
# recommended level; it builds in less than half the time of -O3) with asserts on: assert() and
# UMIROPE_ASSERT (CONTRIBUTING.md, "Asserts"). Left out here, to keep CI under 30 minutes: the
# slowest families under ASan (each 40-80 s), which loop the same code over every speed and
# direction and run whole in `make test`; tests/support/sanitizer.hpp scales the other heavy
# sweeps down under the sanitizers.
SANITIZE_SKIP := SlopeAdversary.EndDrivenThroughATip|CliProgress\.|SlopeCollision.ThrownEndNeverEntersAnySlope
sanitize: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE='-O1 -DUMIROPE_ASSERTS' -DUMIROPE_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS) --target umirope-tests umirope_cli umirope-demo
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -LE slow -E '$(SANITIZE_SKIP)'

# The demo and the game as a web page (web/README.md): emscripten builds it into
# $(WEB_BUILD)/site/, plain files any web server can serve; web-test drives Debian's
# headless Chromium over it with chromedriver. Emscripten's JS optimiser needs the `acorn` module,
# which Debian installs for its own Node.js under /usr/share/nodejs; a Node.js from elsewhere
# (nodesource, nvm) does not look there, so every emscripten step is given this NODE_PATH.
WEB_BUILD    ?= build-web
WEB_PORT     ?= 8000
WEB_PACKAGES := emscripten cmake make nlohmann-json3-dev python3 chromium chromium-driver
WEB_ENV      := NODE_PATH=/usr/share/nodejs$${NODE_PATH:+:$$NODE_PATH}
WEB_CMAKE_FLAGS ?= $(filter -DUMIROPE_WERROR=%,$(CMAKE_FLAGS))
.PHONY: web web-deps web-serve web-test
web-deps:
	@$(MAKE) --no-print-directory deps PACKAGES="$(WEB_PACKAGES)"

web: web-deps
	$(WEB_ENV) emcmake cmake -S web -B $(WEB_BUILD) -DCMAKE_BUILD_TYPE=Release $(WEB_CMAKE_FLAGS)
	$(WEB_ENV) cmake --build $(WEB_BUILD) -j $(JOBS)
	@echo "web: the site is in $(WEB_BUILD)/site/ (make web-serve serves it on http://127.0.0.1:$(WEB_PORT)/)"

web-serve: web
	python3 web/serve.py $(WEB_BUILD)/site --port $(WEB_PORT)

# Builds the site and the native command (the one target, in $(BUILD)), then checks every page in
# headless Chromium against it: web/test/web_test.py says what. Screenshots in $(WEB_BUILD)/shots/.
web-test: web deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS) --target umirope_cli
	python3 web/test/web_test.py --site $(WEB_BUILD)/site --shots $(WEB_BUILD)/shots --umirope $(BUILD)/bin/umirope

# The committed .clang-format. format-check fails (and lists the files) when a C++ file under
# FORMAT_DIRS is not formatted; `make format` rewrites them in place.
FORMAT_DIRS ?= include src toolkit game render apps tests bench fuzz web
# The consumer programs are the README's snippets, byte for byte (Readme.ConsumerFilesAreTheReadmeSnippets).
FORMAT_FILES = $(shell git ls-files $(FORMAT_DIRS) | grep -E '\.(cpp|hpp|h)$$' | grep -v '^tests/consumers/')
format-check:
	@command -v clang-format >/dev/null || $(MAKE) --no-print-directory deps PACKAGES=clang-format
	@bad=""; for f in $(FORMAT_FILES); do \
	  clang-format --dry-run --Werror "$$f" >/dev/null 2>&1 || bad="$$bad $$f"; \
	done; \
	if [ -n "$$bad" ]; then echo "not formatted (make format):$$bad" | fold -s -w 100; exit 1; fi; \
	echo "format-check: $(words $(FORMAT_FILES)) files formatted"

format:
	clang-format -i $(FORMAT_FILES)

# What CI runs (.ci/run): the README's test command, then the sanitizer job, then every fuzzer
# for 30 s, then the web page in headless Chromium. About 28 minutes on a 2-core machine, under
# CI's 30 (docs/reliability.md): at 60 s a fuzzer, a run took 29.9.
ci:
	@start=$$(date +%s); \
	$(MAKE) --no-print-directory format-check && \
	$(MAKE) --no-print-directory test && t1=$$(date +%s) && \
	$(MAKE) --no-print-directory sanitize && t2=$$(date +%s) && \
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=30 && t3=$$(date +%s) && \
	$(MAKE) --no-print-directory web-test && t4=$$(date +%s) && \
	echo "ci: test $$((t1 - start)) s, sanitize $$((t2 - t1)) s, fuzz $$((t3 - t2)) s, web $$((t4 - t3)) s, total $$((t4 - start)) s"

clean:
	rm -rf $(BUILD) $(WEB_BUILD) out
