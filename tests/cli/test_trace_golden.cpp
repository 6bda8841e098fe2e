// `umirope trace` prints the same bytes as the golden lines in tests/data/trace/ (cases.txt lists
// the cases). The golden files were written before trace's JSON went through nlohmann, whose
// spelling of numbers differs from trace's own ("4.0" for 4), so they hold the spelling too.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "support/cli_run.hpp"
#include "umirope/detail/lines.hpp"

namespace umirope {
namespace {

using testing::CliRun;
using testing::runUmirope;
using testing::slurpFile;

// "" when the texts are equal, else the first line that differs, numbered from 1, in both.
std::string firstDifference(const std::string& got, const std::string& want) {
    LineReader a(got), b(want);
    while (true) {
        const auto x = a.next(), y = b.next();
        if (!x && !y) return "";
        const std::string_view gx = x ? x->text : "(end)", wy = y ? y->text : "(end)";
        if (!x || !y || gx != wy || x->last != y->last)
            return "line " + std::to_string(x ? x->number : y->number) + ":\n  got  " + std::string(gx) + "\n  want " +
                   std::string(wy);
    }
}

TEST(TraceGolden, EveryCasePrintsItsGoldenLinesByteForByte) {
    const std::string data = std::string(UMIROPE_SOURCE_DIR) + "/tests/data/";
    const std::string cases = slurpFile(data + "trace/cases.txt");
    ASSERT_FALSE(cases.empty()) << "no " << data << "trace/cases.txt";
    int checked = 0;
    LineReader lines(cases);
    while (const auto line = lines.next()) {
        if (line->text.empty() || line->text.front() == '#') continue;
        std::istringstream in{std::string(line->text)};
        std::string name, map, anchor, speed;
        ASSERT_TRUE(in >> name >> map >> anchor >> speed) << "cases.txt:" << line->number << ": NAME MAP ANCHOR SPEED";
        const CliRun r = runUmirope("trace --map '" + data + map + ".txt' --anchor " + anchor + " --path-file '" +
                                    data + map + ".path' --speed " + speed);
        ASSERT_EQ(r.code, 0) << name << ": " << r.err;
        const std::string golden = slurpFile(data + "trace/" + name + ".jsonl");
        ASSERT_FALSE(golden.empty()) << "no golden lines for " << name;
        EXPECT_EQ(firstDifference(r.out, golden), "") << name << " (tools/trace-golden rewrites a golden file)";
        ++checked;
    }
    EXPECT_EQ(checked, 16) << "cases.txt lists 16 cases";
}

} // namespace
} // namespace umirope
