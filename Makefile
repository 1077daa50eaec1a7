# Porcelain over CMake. `make` installs what is missing, builds, and runs the quick
# reproduction of the paper (examples/paper); `make test` runs the whole suite.
BUILD      ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
JOBS       ?= 2
FUZZ_SECONDS ?= 60

# Debian packages: the build, the interoperability tests (lammps, ASE, MDAnalysis, h5py),
# the fuzzers (clang), the figures (gnuplot), the format check (clang-format) and the cluster
# examples' tests (Slurm, munge, GNU parallel), the real LIGGGHTS and YADE runs of the VTK tests,
# and the Python module (pybind11, its tests with pytest, pandas, Dask, the notebook's matplotlib and
# nbclient).
DEB_PACKAGES = cmake g++ make pkg-config libeigen3-dev libhdf5-dev libfftw3-dev libgsl-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libfmt-dev zlib1g-dev \
  clang libclang-rt-14-dev libomp-dev lammps liggghts yade python3-ase python3-mdanalysis python3-h5py python3-numpy \
  gnuplot-nox time clang-format \
  libpugixml-dev libzstd-dev python3-vtk9 python3-meshio slurm-wlm munge parallel \
  pybind11-dev python3-dev python3-pytest python3-pandas python3-dask python3-distributed \
  python3-matplotlib python3-nbformat python3-nbclient python3-ipykernel

SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

PREFIX ?= /usr/local

.PHONY: all deps build test test-asan golden format format-check fuzz bench clean install

all: deps build
	$(MAKE) -C examples/paper -j$(JOBS) TOOLS=$(abspath $(BUILD))/tools
	@echo "kin: the quick reproduction is in examples/paper/out/quick: figures fig1.png ... fig10.png (fig10: the diffusivity beside the paper)," \
	  "the fitted exponents beside the paper's in results.md (and results.tsv), every measured number" \
	  "with its block error in summary.tsv"

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "kin: installing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# The tools, the libraries with their headers and CMake package, and the Python module into
# Debian's python3's site folder under PREFIX (lib/python3.X/dist-packages: on its path for
# /usr/local; for another PREFIX, PYTHONPATH=PREFIX/lib/python3.X/dist-packages).
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Rewrites the golden outputs (tests/golden/expected) from the tools as built: for a change that
# means to move a result; the diff of tests/golden is what its reviewer reads.
golden: build
	bash tests/golden/run.sh --update $(BUILD)/tools tests/golden/tools.cases tests/golden/dem.cases

# The code as .clang-format lays it out: `format` rewrites, `format-check` (CI) fails on a change.
FORMATTED = $(shell git ls-files '*.cpp' '*.hpp')
format:
	clang-format -i $(FORMATTED)
format-check: deps
	@clang-format --dry-run --Werror $(FORMATTED) && echo "format-check: $(words $(FORMATTED)) files as .clang-format lays them out"

# AddressSanitizer + UBSan over the unit and tool tests (interop tests run in `make test`).
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKIN_SANITIZE=ON -DKIN_BENCH=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -L 'unit|tools'

# libFuzzer targets, one per reader, each run for FUZZ_SECONDS (H5MD seeds are made from the
# text seeds). Leak checking is left to `make test-asan`: libhdf5 itself leaks a little on
# corrupt files, and its huge allocations from corrupt headers return null, as in production.
# H5MD twice. fuzz_h5md reads as kin does, in kin's H5MD reader process (kin-h5md-reader), where
# libhdf5 1.10's own crashes and endless loops on corrupt files (seen: a bad free in
# H5O__link_reset, a null memcpy in H5F__accum_read, an endless loop in H5HG_read) are error
# lines: any crash fails it. fuzz_h5md_reader fuzzes the reader's code in this process, guided
# by its coverage; libhdf5 crashes and hangs it there, so it goes on past them, keeping each as
# an artifact in $(FUZZ_BUILD), and fuzz/triage_h5md.sh runs each again: a crash in kin's code
# fails, and so does any crash or hang that fuzz_h5md does not read as an error. (It runs first:
# what its coverage found is fuzz_h5md's corpus too.)
H5MD_READER_FUZZ_FLAGS = -fork=1 -ignore_timeouts=1 -ignore_ooms=1 -ignore_crashes=1

fuzz: build
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKIN_FUZZ=ON -DBUILD_TESTING=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_lammps_dump fuzz_extxyz fuzz_h5md fuzz_h5md_reader fuzz_mercury fuzz_vtk fuzz_kin_stream fuzz_checkpoint make_checkpoint_seed kin-h5md-reader
	@mkdir -p $(FUZZ_BUILD)/seeds/h5md && for s in fuzz/seeds/lammps_dump/* fuzz/seeds/extxyz/*; do \
	  $(BUILD)/tools/kin-convert -q --frames 0 $$s $(FUZZ_BUILD)/seeds/h5md/$$(basename $$s).h5 || exit 1; done
	@mkdir -p $(FUZZ_BUILD)/seeds/kin_stream && for s in fuzz/seeds/lammps_dump/* fuzz/seeds/extxyz/*; do \
	  $(BUILD)/tools/kin-convert -q --frames 0:2 $$s $(FUZZ_BUILD)/seeds/kin_stream/$$(basename $$s).kinf 2>/dev/null || \
	  $(BUILD)/tools/kin-convert -q --frames 0 $$s $(FUZZ_BUILD)/seeds/kin_stream/$$(basename $$s).kinf || exit 1; done
	@mkdir -p $(FUZZ_BUILD)/seeds/checkpoint && $(FUZZ_BUILD)/fuzz/make_checkpoint_seed $(FUZZ_BUILD)/seeds/checkpoint/run.ckpt
	@export KIN_H5MD_READER=$(abspath $(FUZZ_BUILD))/tools/kin-h5md-reader; \
	for t in lammps_dump extxyz mercury vtk kin_stream h5md_reader h5md checkpoint; do \
	  corpus=$${t%_reader}; mkdir -p $(FUZZ_BUILD)/corpus/$$corpus; seeds=fuzz/seeds/$$corpus; \
	  [ -d $$seeds ] || seeds=$(FUZZ_BUILD)/seeds/$$corpus; \
	  extra=""; [ $$t = h5md_reader ] && extra="$(H5MD_READER_FUZZ_FLAGS)"; \
	  echo "fuzz_$$t: $(FUZZ_SECONDS) s"; \
	  ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=0 $(FUZZ_BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=4096 -detect_leaks=0 -max_len=262144 -timeout=10 $$extra \
	    -artifact_prefix=$(FUZZ_BUILD)/fuzz_$$t- $(FUZZ_BUILD)/corpus/$$corpus $$seeds || [ $$t = h5md_reader ] || exit 1; \
	  if [ $$t = h5md_reader ]; then bash fuzz/triage_h5md.sh $(FUZZ_BUILD)/fuzz/fuzz_h5md_reader $(FUZZ_BUILD)/fuzz/fuzz_h5md \
	    $(FUZZ_BUILD)/fuzz_h5md_reader-crash-* $(FUZZ_BUILD)/fuzz_h5md_reader-timeout-* || exit 1; fi; \
	done

bench: build
	bash bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
