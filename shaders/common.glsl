// Shared declarations for every stage.
//
// FF_INTERP is `flat` under glShadeModel(GL_FLAT) and empty otherwise.
// Provoking vertices come out right because primitives.py orders every
// decomposed primitive so the GL 2.1 provoking vertex is emitted last.
#ifdef FF_FLAT
#define FF_INTERP flat
#else
#define FF_INTERP
#endif

// What one vertex carries from stage to stage (matched by block name).
#define FF_VERTEX_BLOCK FFVertex { FF_INTERP vec4 color; }
