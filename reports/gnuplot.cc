#include "reports/gnuplot.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/error.h"

namespace photomodel {
namespace fs = std::filesystem;
namespace {

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw InputError(path.string(), "cannot write file");
}

}  // namespace

std::string GnuplotProgram() {
  const char* env = std::getenv("PHOTOMODEL_GNUPLOT");
  return env && *env ? env : "gnuplot";
}

bool GnuplotAvailable() {
  const std::string command = ShellQuote(GnuplotProgram()) + " --version > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string FullGnuplotScript(const Figure& f) {
  const std::string size = std::to_string(f.width) + "," + std::to_string(f.height);
  std::string s;
  s += "# " + f.title + "\n";
  s += "# Written by `photomodel report`. Data: " + f.id + ".dat. Restyle freely, then run\n";
  s += "#   gnuplot " + f.id + ".gp\n# in this folder to redraw " + f.id + ".png and " + f.id +
       ".svg.\n";
  s += "set encoding utf8\n";
  s += "set terminal pngcairo size " + size + " noenhanced font 'sans,10'\n";
  s += "set output '" + f.id + ".png'\n";
  s += f.script;
  if (!f.script.empty() && f.script.back() != '\n') s += "\n";
  s +=
      "set terminal svg size " + size + " dynamic noenhanced font 'sans,10' background '#ffffff'\n";
  s += "set output '" + f.id + ".svg'\n";
  if (f.multiplot) {
    s += f.script;
    if (!f.script.empty() && f.script.back() != '\n') s += "\n";
  } else {
    s += "replot\n";
  }
  s += "unset output\n";
  return s;
}

void WriteFigure(const std::string& figures_dir, Figure& f, bool run_gnuplot) {
  const fs::path dir(figures_dir);
  fs::create_directories(dir);
  WriteFile(dir / (f.id + ".dat"), f.data);
  WriteFile(dir / (f.id + ".gp"), FullGnuplotScript(f));
  f.drawn = false;
  if (!run_gnuplot) return;
  fs::remove(dir / (f.id + ".png"));
  fs::remove(dir / (f.id + ".svg"));
  const std::string command = "cd " + ShellQuote(dir.string()) + " && " +
                              ShellQuote(GnuplotProgram()) + " " + ShellQuote(f.id + ".gp") +
                              " > " + ShellQuote(f.id + ".log") + " 2>&1";
  const int rc = std::system(command.c_str());
  f.drawn = rc == 0 && fs::exists(dir / (f.id + ".png")) && fs::exists(dir / (f.id + ".svg")) &&
            fs::file_size(dir / (f.id + ".png")) > 0;
  if (f.drawn) fs::remove(dir / (f.id + ".log"));
}

std::string EmptyPlotScript(const std::string& message) {
  return "set label 1 " + GnuplotQuote(message) + " at graph 0.5, 0.5 center\nplot 2 notitle\n";
}

std::string DatNumber(double value) { return std::isnan(value) ? "NaN" : ExactNumber(value); }
}  // namespace photomodel
