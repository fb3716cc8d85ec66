// The config toolkit (collbing/configio): locale-independent numbers, lists, file reading and
// the XML reader's "file:line: what is wrong" messages.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>

#include "collbing/configio/files.h"
#include "collbing/configio/numbers.h"
#include "collbing/configio/text.h"
#include "collbing/configio/xml_reader.h"

namespace cio = collbing::configio;

TEST_CASE("parseReal reads whole decimal numbers and nothing else") {
  CHECK(cio::parseReal("1.5") == 1.5);
  CHECK(cio::parseReal(" +2e3\t") == 2000.0);
  CHECK(cio::parseReal(".25") == 0.25);
  CHECK_FALSE(cio::parseReal("").has_value());
  CHECK_FALSE(cio::parseReal("1.5m").has_value());
  CHECK_FALSE(cio::parseReal("0x10").has_value());
  CHECK_FALSE(cio::parseReal("inf").has_value());
  CHECK_FALSE(cio::parseReal("nan").has_value());
  CHECK_FALSE(cio::parseReal("1e400").has_value());
}

TEST_CASE("isNonFiniteReal tells inf, nan and out-of-range numbers from non-numbers") {
  CHECK(cio::isNonFiniteReal("inf"));
  CHECK(cio::isNonFiniteReal("nan"));
  CHECK(cio::isNonFiniteReal("1e400"));
  CHECK_FALSE(cio::isNonFiniteReal("1.5"));
  CHECK_FALSE(cio::isNonFiniteReal("ten"));
}

namespace {
/// A C++ locale whose numbers use a decimal comma (as de_DE's do), installable without any
/// system locale.
struct DecimalComma : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
};
}  // namespace

TEST_CASE("numbers are read and written with a decimal point under a decimal-comma locale") {
  const std::locale saved =
      std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  std::ostringstream stream;
  stream << 0.5;
  CHECK(stream.str() == "0,5");  // what a stream-based formatter would print here
  CHECK(cio::formatNumber(0.5) == "0.5");
  CHECK(cio::formatExact(0.25) == "0.25");
  CHECK(cio::parseReal("0.5") == 0.5);
  CHECK_FALSE(cio::parseReal("0,5").has_value());
  std::locale::global(saved);
}

TEST_CASE("formatNumber prints six significant digits and formatExact round-trips") {
  CHECK(cio::formatNumber(0.1) == "0.1");
  CHECK(cio::formatNumber(1e6) == "1e+06");
  CHECK(cio::formatNumber(3.14159265) == "3.14159");
  CHECK(cio::formatExact(0.1) == "0.1");
  CHECK(cio::formatExact(3.14159265) == "3.14159265");
  CHECK(cio::parseReal(cio::formatExact(1.0 / 3.0)) == 1.0 / 3.0);
}

TEST_CASE("integers are whole decimal numbers within their type") {
  CHECK(cio::parseInteger("-12") == -12);
  CHECK_FALSE(cio::parseInteger("12.0").has_value());
  CHECK_FALSE(cio::parseInteger(" 12").has_value());
  CHECK(cio::parseUnsigned("18446744073709551615") == 18446744073709551615ull);
  CHECK_FALSE(cio::parseUnsigned("18446744073709551616").has_value());
  CHECK_FALSE(cio::parseUnsigned("-1").has_value());
}

TEST_CASE("splitList splits on commas and whitespace and drops empty pieces") {
  CHECK(cio::splitList("a, b,,c\n d") == std::vector<std::string>{"a", "b", "c", "d"});
  CHECK(cio::splitList(" , ").empty());
  CHECK(cio::trimSpace("\r\n x y \t") == "x y");
}

TEST_CASE("readTextFile says why a file cannot be read") {
  collbing::base::Diagnostics d;
  CHECK_FALSE(cio::readTextFile("no/such.xml", d).has_value());
  CHECK_FALSE(cio::readTextFile("no/such/environment.xml", d, "environment file").has_value());
  CHECK_FALSE(cio::readTextFile("tests", d, "agents file").has_value());
  CHECK(d.str() ==
        "no/such.xml: no such file\n"
        "no/such/environment.xml: cannot open the environment file: no such file\n"
        "tests: cannot open the agents file: not a regular file\n");

  const auto path = std::filesystem::temp_directory_path() / "collbing_configio_test.txt";
  std::ofstream(path, std::ios::binary) << "a\r\nb";
  CHECK(cio::readTextFile(path, d) == std::string("a\r\nb"));
  std::filesystem::remove(path);
}

TEST_CASE("the XML reader reports each problem at its file and line") {
  const std::string xml = "<root>\n  <box size=\"-1\" colour=\"red\" count=\"x\"/>\n</root>\n";
  collbing::base::Diagnostics d;
  cio::XmlReader r(xml, "b.xml", d);
  pugi::xml_document doc;
  REQUIRE(r.load(doc));
  const pugi::xml_node box = cio::rootElement(doc).child("box");
  CHECK(r.line(box) == 2);
  CHECK_FALSE(r.real(box, "size", cio::Bounds::positive()).has_value());
  CHECK(r.integer(box, "count", 7, 0, 10) == 7);
  r.onlyAttributes(box, {"size", "count"});
  CHECK_FALSE(r.text(box, "name").has_value());
  r.report(box, "a box needs a name");
  CHECK(d.str() ==
        "b.xml:2: <box>: attribute 'size' = -1 must be > 0\n"
        "b.xml:2: <box>: attribute 'count' = \"x\" is not an integer\n"
        "b.xml:2: <box>: unknown attribute 'colour'\n"
        "b.xml:2: <box>: missing attribute 'name'\n"
        "b.xml:2: a box needs a name\n");

  collbing::base::Diagnostics bad;
  cio::XmlReader broken("<a>\n<b>\n</a>", "m.xml", bad);
  CHECK_FALSE(broken.load(doc));
  CHECK(bad.str() == "m.xml:3: malformed XML: Start-end tags mismatch\n");
}
