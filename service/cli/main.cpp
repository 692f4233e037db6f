// `spectra`: the command line of the spectra renderer.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "root_hint.h"
#include "spectra/scene/scene_error.h"

namespace {

const char* kUsage =
    "usage:\n"
    "  spectra render SCENE.xml [-D name=value]... [--spp N] [-t THREADS] [--seed S]\n"
    "                 [--spectral-bins N] [--exposure STOPS] [--root DIR] -o OUT.exr\n"
    "  spectra info SCENE.xml [-D name=value]... [--root DIR]\n"
    "  spectra submit --server HOST:PORT SCENE.xml [--sweep name=v1,v2,...]\n"
    "                 [--sweep name=start:stop:step]... [--zip] [--spp N] [--seed S]\n"
    "                 [--exposure STOPS] [--timeout SECONDS] [--token-file FILE] [--tls-ca PEM]\n"
    "                 [--root DIR] -o DIR\n"
    "  (--root DIR: the folder the scene's files may come from; default the scene's folder)\n"
    "  (render without --sweep, and info, also take serve's input limit flags, --max-image-texels N ...)\n"
    "  spectra optics [--ambient N] [--layer N[,K]:THICKNESS_NM]... --substrate N[,K]\n"
    "                 [--angle DEG] --lambda START:STOP:STEP   (CSV of R and T, s and p)\n"
    "  spectra serve [--listen 127.0.0.1:50051] [--results DIR] [-t THREADS] [--parallel-points N]\n"
    "                [--token-file FILE] [--tls-cert PEM --tls-key PEM] [--max-resolution PX]\n"
    "                [--max-spp N] [--max-points N] [--max-request-bytes N] [--max-queued-jobs N]\n"
    "                [--max-upload-files N] [--max-parse-seconds S] [--max-xml-bytes N]\n"
    "                [--max-included-files N] [--max-file-bytes N] [--max-mesh-bytes N]\n"
    "                [--max-image-texels N] [--max-ply-elements N] [--max-ply-properties N]\n"
    "                [--max-job-memory-bytes N]\n"
    "  spectra sweep plan SCENE.xml [--sweep ...]... [--zip] [--spp N] [--seed S] [--exposure STOPS]\n"
    "                 [--root DIR] [--points-per-task K] -o PLAN_DIR\n"
    "  spectra sweep run PLAN_DIR [--task I] [-t THREADS]\n"
    "                 (without --task: $SLURM_ARRAY_TASK_ID, else $JOB_COMPLETION_INDEX)\n"
    "  spectra sweep status PLAN_DIR\n"
    "  spectra sweep gather PLAN_DIR -o DIR   (exit 1 and the missing tasks, as 3,17,42, on stdout)\n"
    "exit codes: 0 success, 2 bad input, 1 internal error\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "render") return spectra::cli::render_command(argc, argv);
    if (command == "info") return spectra::cli::info_command(argc, argv);
    if (command == "submit") return spectra::cli::submit_command(argc, argv);
    if (command == "optics") return spectra::cli::optics_command(argc, argv);
    if (command == "serve") return spectra::cli::serve_command(argc, argv);
    if (command == "sweep") return spectra::cli::sweep_command(argc, argv);
    std::fprintf(stderr, "spectra: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const spectra::cli::UsageError& e) {
    std::fprintf(stderr, "spectra %s: %s\n%s", command.c_str(), e.what(), kUsage);
    return 2;
  } catch (const spectra::SceneError& e) {
    std::fprintf(stderr, "spectra %s: %s\n", command.c_str(), spectra::cli::with_root_hint(e.what()).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "spectra %s: out of memory\n", command.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spectra %s: internal error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
