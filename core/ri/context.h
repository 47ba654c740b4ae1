#pragma once
// RiContext: the RenderMan Interface graphics state driven by RIB requests.
// It keeps the options (saved by FrameBegin), the attribute and transform
// stacks, named coordinate systems, lights, object definitions and the Declare
// table, builds primitives through the geometry factories and hands a filled
// Scene to the frame handler at every WorldEnd.
//
// Requests are handled by member functions grouped by kind, one file each:
// block_requests.cpp (FrameBegin, WorldBegin, AttributeBegin, ...),
// options_requests.cpp, attribute_requests.cpp, shader_requests.cpp,
// transform_requests.cpp, geometry_requests.cpp, object_instances.cpp,
// motion_blocks.cpp, solid_requests.cpp (SolidBegin/End), declarations.cpp (Declare),
// unsupported_requests.cpp.
// The dispatch table in context.cpp names every request.
//
// Errors in a request throw RibError (the parser reports them and goes on);
// the state is left as it was before the request. Warnings go to the sink.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/blobby_repeller.h"
#include "core/scene/attributes.h"
#include "core/ri/declarations.h"
#include "core/ri/moving_transform.h"
#include "core/ri/shader_reuse.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"
#include "core/rib/request_handler.h"
#include "core/scene/options.h"
#include "core/scene/scene.h"
#include "core/scene/solid.h"
#include "core/sl/shader_search.h"
#include "core/sl/sl_shader.h"
#include "core/texture/texture_context.h"
#include "core/util/diagnostics.h"

namespace reyes {

class RequestArgs;
struct PrimitiveSetup;
struct CProcedural;

// Bounds on what a scene can make the interface do.
struct RiLimits {
  int maxInstanceDepth = 64;  // ObjectInstance inside object definitions
  // Requests replayed by object instances in one world: instancing multiplies,
  // and a few lines of RIB must not keep a server busy for ever.
  size_t maxInstancedRequests = size_t(1) << 24;
  int maxProceduralDepth = 64;    // procedurals that make procedurals
  double runProgramSeconds = 60;  // a RunProgram's time to answer
  // RunProgram and DynamicLoad run code the scene names. A render server,
  // which runs only what it was shipped, refuses them.
  bool runsSceneCode = true;
};

class RiContext : public RequestHandler {
 public:
  using FrameHandler = std::function<void(Scene&)>;

  // `onWorldEnd` receives each frame's Scene; it may move the surfaces out.
  RiContext(DiagnosticSink& sink, FrameHandler onWorldEnd, RiLimits limits = {});
  ~RiContext() override;
  RiContext(const RiContext&) = delete;
  RiContext& operator=(const RiContext&) = delete;

  // Where procedurals read their archives, and the limits they parse under
  // (the renderer's, the server's shipped files). Without it a procedural
  // that reads a file is an error when it is expanded. Kept by every
  // procedural made: it must serve reads from any thread for as long.
  void setProceduralInput(std::shared_ptr<FileSystem> files, const ParseLimits& limits);

  void handle(Request& request) override;
  // Warns about blocks still open at the end of the input and closes them
  // (an unclosed world is not rendered).
  void endOfInput(const FileLoc& where) override;
  // For the C interface (core/ri/c_api), which has no RIB text for these.
  // RiProcedural with a subdivide function of the plug-in's own; `bound` is
  // in the current space. Checked as the Procedural request is (throws
  // RibError); the procedural owns the data only once this returns.
  void cProcedural(const CProcedural& procedural, const std::vector<double>& bound, const FileLoc& loc);
  // RiReadArchive: the archive's requests, read as a ReadArchive in RIB
  // reads them (Option "searchpath" "archive"; a relative path beside the
  // RIB file of the DynamicLoad).
  void readArchive(const std::string& name, const FileLoc& loc);
  // Option "searchpath" "archive" as it stands.
  std::vector<std::string> archiveSearchPath() const override { return options_.archiveSearchPath; }

  // The current state, for tools and tests.
  const Options& options() const { return options_; }
  const Attributes& attributes() const { return *attributes_; }
  const std::shared_ptr<const Attributes>& attributesPtr() const { return attributes_; }
  // Maps the current (object) coordinate system to camera space.
  const glm::dmat4& cameraFromCurrent() const { return ctm_; }
  // The transform current at WorldBegin (identity before it).
  const glm::dmat4& cameraFromWorld() const { return cameraFromWorld_; }
  const DeclarationTable& declarations() const { return declarations_; }
  int frameNumber() const { return frameNumber_; }
  bool inWorld() const { return inWorld_; }
  int framesRendered() const { return framesRendered_; }  // WorldEnd calls so far
  size_t openBlockCount() const;
  // Where Surface and LightSource read Shading Language shaders (not owned;
  // null: the local disk).
  void setShaderFiles(sl::ShaderFiles* files) {
    shaderFiles_ = files;
    shadersFound_.clear();
  }
  // Where shaders read texture files (null: the local disk).
  void setTextureFiles(std::shared_ptr<TextureFiles> files) { textureFiles_ = std::move(files); }
  // Where the Make* requests read and write (null: the local disk, made at
  // once). The farm's dispatcher makes them; its servers skip them.
  using TextureMaker = std::function<void(const MakeTextureJob&, const FileLoc&)>;
  void setTextureMaker(TextureMaker maker) { textureMaker_ = std::move(maker); }
  // Sees every string a Shading Language shader is given or defaults to,
  // with the world's textures: the dispatcher ships the files they name.
  using TextureNameObserver = std::function<void(const std::string&, TextureContext&)>;
  void observeTextureNames(TextureNameObserver observer) { textureNames_ = std::move(observer); }

 private:
  // What each request is, for the checks made before its handler runs.
  enum class Kind {
    Structure,    // FrameBegin, WorldBegin, ...: not inside object definitions
    Option,       // not inside a world block
    Attribute,    // Color, Surface, Basis, ...
    Transform,
    Block,        // AttributeBegin/End, TransformBegin/End
    Light,        // LightSource, AreaLightSource: not inside object definitions
    Geometry,     // only inside a world block
    Instance,     // ObjectInstance: only inside a world block
    ObjectBlock,  // ObjectBegin/End
    Motion,       // MotionBegin/End
    Declaration,  // Declare: takes effect at once, even while recording an object
    Unsupported,  // accepted and ignored with a warning
    Other,        // version
  };
  using Handler = void (RiContext::*)(RequestArgs&);
  struct RequestEntry {
    Handler handler;
    Kind kind;
  };

  enum class BlockKind;  // context_state.h, with the structures below
  struct Block;
  struct ObjectDefinition;
  struct ObjectRecording;
  struct MotionBlock;

 public:
  // The state a Procedural request was made in, kept by the procedural
  // (procedurals.cpp) and restored to expand it.
  struct ProceduralState;
  // Runs the requests `parse` feeds a context in that state (inside a world
  // block) and returns the surfaces they made. `pluginRibFile`: the RIB file
  // of the DynamicLoad whose plug-in makes the requests (empty: they are RIB
  // of their own).
  static SurfaceList expandInState(const ProceduralState& state, DiagnosticSink& sink,
                                   const std::function<void(RiContext&)>& parse,
                                   const std::string& pluginRibFile = {});

 private:
  static const RequestEntry* findRequest(const std::string& name);
  void run(Request& request, const RequestEntry& entry);
  void record(Request& request, const RequestEntry& entry);
  // Inside MotionBegin/End (motion_blocks.cpp): one request per time sample.
  void runMotionSample(Request& request, const RequestEntry& entry);
  // A transformation while ctm_ or the camera moves: applied at every key.
  void runUnderMovingTransform(Request& request, const RequestEntry& entry);
  // The primitive built at each time sample, zipped into moving surfaces.
  void addMovingPrimitive(RequestArgs& args, const std::function<void(const PrimitiveSetup&, SurfaceList&)>& factory);
  void addMovingSurfaces(const std::vector<double>& times, std::vector<SurfaceList>&& keys, const FileLoc& loc,
                         const std::string& request);

  // Copy-on-write: the attributes primitives already hold never change.
  Attributes& editAttributes();
  void addSurfaces(SurfaceList&& surfaces);
  // "Sphere", or `Sphere "name"` under Attribute "identifier" "name".
  std::string primitiveLabel(const std::string& request) const;
  // Runs a geometry factory with the current attributes and transformation.
  void addPrimitive(RequestArgs& args, const ParamList& params,
                    const std::function<void(const PrimitiveSetup&, SurfaceList&)>& factory);
  void setTransform(const glm::dmat4& m, RequestArgs& args);
  void concatTransform(const glm::dmat4& m, RequestArgs& args) { setTransform(ctm_ * m, args); }
  void pushBlock(BlockKind kind, const FileLoc& loc);
  void popBlock();
  void closeBlocksAbove(size_t depth, const std::string& request, bool asErrors);
  static const char* beginRequestName(BlockKind kind);  // "AttributeBegin", ...
  void finishWorld(const FileLoc& loc);
  // An Info diagnostic, the first time `key` is seen.
  // The spaces and error reporter of a Shading Language shader made now.
  sl::ShaderSetup slSetup() const;
  void infoOnce(const std::string& key, const FileLoc& loc, const std::string& request, const std::string& message);

  // block_requests.cpp
  void frameBegin(RequestArgs& args);
  void frameEnd(RequestArgs& args);
  void worldBegin(RequestArgs& args);
  void worldEnd(RequestArgs& args);
  void attributeBegin(RequestArgs& args);
  void attributeEnd(RequestArgs& args);
  void transformBegin(RequestArgs& args);
  void transformEnd(RequestArgs& args);
  void endBlock(RequestArgs& args, BlockKind kind);
  void version(RequestArgs& args);
  // options_requests.cpp
  void format(RequestArgs& args);
  void frameAspectRatio(RequestArgs& args);
  void screenWindow(RequestArgs& args);
  void cropWindow(RequestArgs& args);
  void projection(RequestArgs& args);
  void clipping(RequestArgs& args);
  void shutter(RequestArgs& args);
  void depthOfField(RequestArgs& args);
  void geometricApproximation(RequestArgs& args);
  void pixelSamples(RequestArgs& args);
  void pixelFilter(RequestArgs& args);
  void exposure(RequestArgs& args);
  void quantize(RequestArgs& args);
  void display(RequestArgs& args);
  void hider(RequestArgs& args);
  void relativeDetail(RequestArgs& args);
  void option(RequestArgs& args);
  // attribute_requests.cpp
  void attribute(RequestArgs& args);
  void color(RequestArgs& args);
  void opacity(RequestArgs& args);
  void shadingRate(RequestArgs& args);
  void shadingInterpolation(RequestArgs& args);
  void matte(RequestArgs& args);
  // detail_requests.cpp
  void detail(RequestArgs& args);
  void detailRange(RequestArgs& args);
  void sides(RequestArgs& args);
  void orientation(RequestArgs& args);
  void reverseOrientation(RequestArgs& args);
  void basis(RequestArgs& args);
  // shader_requests.cpp
  void surface(RequestArgs& args);
  void lightSource(RequestArgs& args);
  void displacement(RequestArgs& args);
  void atmosphere(RequestArgs& args);
  void imager(RequestArgs& args);
  void illuminate(RequestArgs& args);
  // transform_requests.cpp
  void identity(RequestArgs& args);
  void transform(RequestArgs& args);
  void concatTransformRequest(RequestArgs& args);
  void translate(RequestArgs& args);
  void rotate(RequestArgs& args);
  void scale(RequestArgs& args);
  void skewRequest(RequestArgs& args);
  void perspectiveRequest(RequestArgs& args);
  void coordinateSystem(RequestArgs& args);
  void coordSysTransform(RequestArgs& args);
  // geometry_requests.cpp
  void sphere(RequestArgs& args);
  void cone(RequestArgs& args);
  void cylinder(RequestArgs& args);
  void disk(RequestArgs& args);
  void paraboloid(RequestArgs& args);
  void hyperboloid(RequestArgs& args);
  void torus(RequestArgs& args);
  void patch(RequestArgs& args);
  void patchMesh(RequestArgs& args);
  void polygon(RequestArgs& args);
  void generalPolygon(RequestArgs& args);
  void pointsPolygons(RequestArgs& args);
  void pointsGeneralPolygons(RequestArgs& args);
  void points(RequestArgs& args);
  void curves(RequestArgs& args);
  // subdivision_requests.cpp
  void subdivisionMesh(RequestArgs& args);
  void blobby(RequestArgs& args);
  // nu_patch_requests.cpp
  void nuPatch(RequestArgs& args);
  // trim_curve_requests.cpp
  void trimCurve(RequestArgs& args);
  // named_geometry_requests.cpp
  void geometry(RequestArgs& args);
  // solid_requests.cpp
  void solidBegin(RequestArgs& args);
  void solidEnd(RequestArgs& args);
  // The innermost open SolidBegin block, or null.
  Block* innermostSolid();
  // procedurals.cpp
  void procedural(RequestArgs& args);
  std::shared_ptr<const ProceduralState> proceduralState() const;
  // object_instances.cpp
  void objectBegin(RequestArgs& args);
  void objectEnd(RequestArgs& args);
  void objectInstance(RequestArgs& args);
  void instantiate(const std::shared_ptr<const ObjectDefinition>& object, const FileLoc& loc);
  // motion_blocks.cpp
  void motionBegin(RequestArgs& args);
  void motionEnd(RequestArgs& args);
  // declarations.cpp
  void declare(RequestArgs& args);
  // unsupported_requests.cpp
  void unsupported(RequestArgs& args);
  void errorHandler(RequestArgs& args);
  // A shader request's parameters, and the shader `name` of `kind` found on
  // the search path (left in `found`; nullopt when there is none). A name
  // the scene has not declared may be declared by that shader.
  ParamList shaderParams(RequestArgs& args, const std::string& name, const std::string& kind, const FileLoc& at,
                         std::optional<sl::FoundShader>& found);
  // Displacement, Atmosphere and Imager take Shading Language shaders only:
  // reads the name and parameters and finds the shader of `kind`, null for
  // "null" (which binds none). Fails the request, keeping the current
  // `slot`, when there is no such shader.
  std::shared_ptr<const sl::Program> slOnlyShader(RequestArgs& args, const std::string& kind, const std::string& slot,
                                                  std::string& name, ParamList& params);
  void archiveRecord(RequestArgs& args);
  // texture_requests.cpp
  void makeTexture(RequestArgs& args);
  void makeLatLongEnvironment(RequestArgs& args);
  void makeCubeFaceEnvironment(RequestArgs& args);
  void makeShadow(RequestArgs& args);
  void runTextureJob(const MakeTextureJob& job, RequestArgs& args);
  // The textures of a world begun at `loc` (its file's directory is the
  // default texture search path).
  std::shared_ptr<TextureContext> makeTextureContext(const FileLoc& loc) const;
  void noteTextureNames(const sl::Program& program, const ParamList& params) const;
  // blobby_ground.cpp: the depth map a Blobby's repelling plane names, read
  // once per world, in the terms of the world's camera (null, with `error`).
  std::shared_ptr<const RepellerGround> repellerGround(const std::string& name, std::string& error);

  DiagnosticSink& sink_;
  sl::ShaderFiles* shaderFiles_ = nullptr;
  std::shared_ptr<TextureFiles> textureFiles_;
  TextureMaker textureMaker_;
  TextureNameObserver textureNames_;
  mutable std::shared_ptr<TextureContext> textures_;  // of the current world
  ShaderReuse<SurfaceShader> lastSurface_;
  std::map<std::string, std::shared_ptr<const RepellerGround>> repellerGrounds_;  // of the current world
  // Of the current world: each shader name is looked for on the search path
  // once, not at each of the thousands of requests that name it.
  std::map<std::string, std::optional<sl::FoundShader>> shadersFound_;
  FrameHandler onWorldEnd_;
  RiLimits limits_;
  DeclarationTable declarations_;

  Options options_;
  std::shared_ptr<const Attributes> attributes_;
  glm::dmat4 ctm_{1.0};
  glm::dmat4 cameraFromWorld_{1.0};
  // Motion blur: ctm_ and cameraFromWorld_ at each time sample while they
  // move (ctm_ and cameraFromWorld_ are then their first keys).
  MovingTransform ctmMotion_, cameraFromWorldMotion_;
  std::map<std::string, glm::dmat4> coordinateSystems_;  // camera from the named space

  int frameNumber_ = 0;
  bool inWorld_ = false;
  int framesRendered_ = 0;
  SurfaceList surfaces_;  // of the current world
  // Lights and objects live until the end of the frame or world block that
  // declared them (saved and restored by those blocks).
  std::vector<std::shared_ptr<const LightShader>> lights_;
  std::map<std::string, std::shared_ptr<const LightShader>> lightHandles_;
  std::map<std::string, std::shared_ptr<const ObjectDefinition>> objects_;

  std::vector<Block> blocks_;
  // The tree of the outermost SolidBegin block open (null: none is open).
  std::shared_ptr<SolidTree> solidTree_;
  std::unique_ptr<ObjectRecording> recording_;
  std::unique_ptr<MotionBlock> motion_;
  int instanceDepth_ = 0;
  size_t instancedRequests_ = 0;  // in the current world
  bool instancingStopped_ = false;
  std::set<std::string> infoReported_;
  std::shared_ptr<FileSystem> proceduralFiles_;
  ParseLimits proceduralLimits_;
  int proceduralDepth_ = 0;  // of the procedural this context expands
  // Requests made by a DynamicLoad plug-in have no RIB file of their own:
  // relative paths in them start from the DynamicLoad's (empty: not a plug-in's).
  std::string pluginRibFile_;
};

}  // namespace reyes
