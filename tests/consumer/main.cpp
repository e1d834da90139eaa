// Certifies a case through the installed library and prints the worst |error| of each pose
// coordinate with its enclosure: consumer CASE_FILE. Exit 2 on bad input, 1 when a proof failed.
#include <cdprbound/Case.hpp>
#include <iostream>
#include <stdexcept>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer CASE_FILE\n";
    return 2;
  }
  try {
    const cdpr::Case c = cdpr::Case::load(argv[1]);
    const cdpr::Json doc = c.certify({{"alpha", 1e-5}});
    int status = 0;
    for (const auto& [coordinate, extrema] : doc["extrema"].items())
      for (const char* sense : {"min", "max"}) {
        const cdpr::Json& e = extrema[sense];
        if (!e["certified"].get<bool>()) status = 1;
        std::cout << coordinate << " " << sense << " " << e["lower"].dump() << " "
                  << e["upper"].dump() << "\n";
      }
    return status;
  } catch (const std::invalid_argument& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 2;
  }
}
