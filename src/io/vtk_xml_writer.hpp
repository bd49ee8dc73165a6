// VTK XML files (the format of https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html)
// with every data array appended as raw binary, each compressed with zlib in the block layout
// of VTK's vtkZLibDataCompressor (header_type UInt64): a header of [number of blocks, block
// size, size of the last block (0 when full), compressed size of each block], then the
// blocks. ParaView, VTK's readers and meshio read them.
//
//   VtkXmlFile file("PolyData");
//   const std::string points = file.array("Points", positions_m, 3);  // a <DataArray .../>
//   file.write(path, "<Piece ...><Points>" + points + "</Points>...</Piece>");
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace buoysim {

class VtkXmlFile {
 public:
  explicit VtkXmlFile(std::string dataSetType);  // "PolyData", "StructuredGrid", ...

  // Appends the values and returns the <DataArray/> element that refers to them.
  std::string array(const std::string& name, std::span<const double> values, int components = 1);
  std::string array(const std::string& name, std::span<const float> values, int components = 1);
  std::string array(const std::string& name, std::span<const std::int64_t> values, int components = 1);

  // Writes <VTKFile><dataSetType dataSetAttributes>body</dataSetType><AppendedData/>, complete
  // under its name, unsynced (io/atomic_file.hpp: the collection that lists it syncs them all).
  void write(const std::filesystem::path& path, const std::string& body, const std::string& dataSetAttributes = {}) const;


 private:
  std::string appendArray(const std::string& name, const char* type, const void* data, std::size_t bytes,
                          std::size_t tuples, int components);

  std::string dataSetType_;
  std::string appended_;
};

// "&", "<", ">", '"' as XML entities, for names and file paths in attributes.
std::string xmlEscaped(const std::string& text);

}  // namespace buoysim
