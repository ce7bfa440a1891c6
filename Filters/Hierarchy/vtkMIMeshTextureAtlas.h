/**
 * @class   vtkMIMeshTextureAtlas
 * @brief   where each base face of a MIMesh lies in a square texture (the normal maps' atlas)
 *
 * Paper section 4.1: "we define a triangular region on 2D image space [for each patch] ...
 * a set of pixels for all patches of an input mesh are packed into a single rectangular
 * image." The layout: the F0 base faces are paired, face 2c and 2c + 1 in cell c of a grid
 * of C = ceil(sqrt(ceil(F0 / 2))) columns and R = ceil(ceil(F0 / 2) / C) rows that spans the
 * whole Size x Size image (cells Size / C texels wide and Size / R high, row 0 at the bottom,
 * as vtkImageData's rows). Each cell is cut along its diagonal: an even face takes the lower
 * left half, its corners c0, c1, c2 at the cell's lower left, lower right and upper left
 * corners; an odd face the upper right half, at the upper right, upper left and lower right
 * corners. Both are counter-clockwise, like the base faces seen from outside. Each triangle
 * is then shrunk about its incentre so that its edges lie Padding texels inside its half
 * cell: two neighbouring triangles are 2 Padding texels apart, the gutter that
 * vtkMIMeshNormalMapBake fills so that bilinear lookups and the first mipmaps never mix two
 * faces. A point with barycentric (u, v) on base face f,
 * p = (1 - u - v) c0 + u c1 + v c2 (vtkMIMeshHierarchy's parameter), is at the same
 * barycentric point of f's atlas triangle.
 *
 * Coordinates: texel (i, j) covers [i, i + 1] x [j, j + 1] in texel units, its centre at
 * (i + 0.5, j + 0.5); texture coordinates are texel units divided by Size, in [0, 1]^2.
 *
 * With 100 base faces (the quadrupeds), 8 x 7 cells of 64 x 73 texels at 512: the triangles
 * cover 72% of the image (GetCoveredFraction).
 *
 * @sa vtkMIMeshNormalMapBake vtkMIMeshExtractLevel vtkMIMeshHierarchy
 */
#ifndef vtkMIMeshTextureAtlas_h
#define vtkMIMeshTextureAtlas_h

#include "MIMeshFiltersHierarchyModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class MIMESHFILTERSHIERARCHY_EXPORT vtkMIMeshTextureAtlas : public vtkObject
{
public:
  /// No faces, Size 512, Padding 0 (automatic).
  static vtkMIMeshTextureAtlas* New();
  vtkTypeMacro(vtkMIMeshTextureAtlas, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The smallest Size accepted: 64 texels.
  static int GetMinimumSize() { return 64; }

  ///@{
  /// The number of base faces F0 laid out. Default 0.
  vtkSetClampMacro(NumberOfFaces, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(NumberOfFaces, vtkIdType);
  ///@}

  ///@{
  /// The image's width and height, in texels (at least GetMinimumSize(): see Check). Default 512.
  vtkSetMacro(Size, int);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /// The distance from each triangle's edges to its half cell's, in texels, clamped to
  /// [0, 16]; 0 is automatic: 2 texels for a Size of 128 and more, 1 below (where 2 would
  /// leave the quadrupeds' 100 faces no texel). Default 0.
  vtkSetClampMacro(Padding, int, 0, 16);
  vtkGetMacro(Padding, int);
  /// The padding used: Padding, or the automatic one.
  int GetPaddingTexels() const
  {
    return this->Padding > 0 ? this->Padding : (this->Size >= 128 ? 2 : 1);
  }
  ///@}

  /// Empty when the layout is usable; else why not: no faces, a Size under GetMinimumSize() or not
  /// one a texture can have (over 16384), or cells too small for the padding (each triangle's
  /// inscribed circle must keep a radius of half a texel inside the padding).
  std::string Check() const;

  ///@{
  /// The grid (see the class doc).
  int GetNumberOfColumns() const;
  int GetNumberOfRows() const;
  ///@}

  /// The corners of base face f's triangle in texel units: x0, y0, x1, y1, x2, y2 for its
  /// corners c0, c1, c2.
  void GetFaceTriangle(vtkIdType f, double corners[6]) const;
  /// The point with barycentric (u, v) on base face f, in texel units.
  void MapToTexel(vtkIdType f, const double uv[2], double xy[2]) const;
  /// The same point as a texture coordinate (texel units / Size).
  void MapToTextureCoordinate(vtkIdType f, const double uv[2], double st[2]) const;
  /// The triangles' total area over the image's.
  double GetCoveredFraction() const;

protected:
  vtkMIMeshTextureAtlas() = default;
  ~vtkMIMeshTextureAtlas() override = default;

  vtkIdType NumberOfFaces = 0;
  int Size = 512;
  int Padding = 0;

private:
  vtkMIMeshTextureAtlas(const vtkMIMeshTextureAtlas&) = delete;
  void operator=(const vtkMIMeshTextureAtlas&) = delete;
};

#endif
