// The report as data: sections of paragraphs, tables and figures, rendered to Markdown and HTML
// by reports/markdown_writer.h and reports/html_writer.h.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "reports/table.h"

namespace photomodel {

// A figure drawn by gnuplot from its data file and script, all kept in figures/ under `id`.
struct Figure {
  Figure() = default;
  Figure(std::string id, std::string title, std::string caption, std::string data,
         std::string script)
      : id(std::move(id)),
        title(std::move(title)),
        caption(std::move(caption)),
        data(std::move(data)),
        script(std::move(script)) {}

  std::string id;  // file stem: figures/<id>.{png,svg,dat,gp}
  std::string title;
  std::string caption;
  std::string data;    // contents of <id>.dat
  std::string script;  // gnuplot commands after terminal and output are set; reads '<id>.dat'
  int width = 900, height = 540;
  // The script draws several panels (`set multiplot`): gnuplot's replot repeats only the last
  // panel, so the SVG runs the whole script again.
  bool multiplot = false;
  bool drawn = false;  // set by DrawFigure once PNG and SVG exist
};

struct Paragraph {
  std::string text;  // plain text; **bold** and `code` are kept in Markdown and mapped in HTML
};

struct BulletList {
  std::vector<std::string> items;
};

using Block = std::variant<Paragraph, BulletList, Table, Figure>;

struct Section {
  Section() = default;
  Section(std::string id, std::string title) : id(std::move(id)), title(std::move(title)) {}

  std::string id;
  std::string title;
  std::vector<Block> blocks;

  void Add(Block block) { blocks.push_back(std::move(block)); }
};

struct ReportDocument {
  std::string title;
  std::vector<std::string> summary;  // the lines a CI job summary shows first
  std::vector<Section> sections;
};

}  // namespace photomodel
