// CSL.g4: the textual syntax of CSL (docs/SYNTAX.md), one to one with the XML
// vocabulary of docs/SEMANTICS.md section 1.
//
//   mcl { ... }   an MCL controller (<MCL>)
//   rpl { ... }   an RPL patch program (<RPL>)
//
// The grammar is LL(1) wherever it can be, so that ANTLR's error reports name a small
// set of expected words. Semantic checks that a grammar cannot express well (update of a
// transition, a token inside a composite mission, duplicate options, the reference frame,
// string escapes, number ranges) are made by frontend/text/detail/ast_builder.cpp with
// their own messages. Keywords are reserved: an id that is a keyword must be quoted.
grammar CSL;

// ---- documents ---------------------------------------------------------------------
document : (mcl | rpl) EOF ;
mcl      : K_MCL '{' element* '}' ;                 // <MCL>
rpl      : K_RPL '{' command* '}' ;                 // <RPL>

// ---- MCL elements --------------------------------------------------------------------
// Tokens and tasks are accepted by the grammar everywhere an element is; the builder
// rejects them inside a composite mission with a specific message.
element  : mission | transition | iarc | oarc | tokenElement | taskElement ;

// <MISSION mid name>: a primitive (= one TRAVEL/TRACK) or a composite ({ elements }).
mission     : K_MISSION id name=quoted? missionBody ;
missionBody : '=' primitive ';'                     // primitive
            | '{' element* '}'                      // composite
            ;

// <TRAVEL>/<TRACK DIMENSION REFERENCE RADIUS WIDTH> with its <POINT>s. The keyword pair
// is the paper's Table I name; options may come in any order, each at most once.
// `at signal NAME` instead of points: placed at a signal's last point (SIGNAL attribute).
primitive       : primitiveKind (point+ | K_AT K_SIGNAL id) primitiveOption* ;
primitiveKind   : K_VISIT (K_POINT | K_LINE)           // TRAVEL 0, TRAVEL 1
                | K_SWEEP K_AREA                       // TRAVEL 2
                | K_LOITER K_POINT                     // TRACK 0
                | K_PATROL (K_LINE | K_AREA)           // TRACK 1, TRACK 2
                ;
point           : '(' number ',' number (K_ALT number)? ')' ;   // <POINT LAT LON ALT>
primitiveOption : K_RADIUS number                      // RADIUS (m)
                | K_WIDTH number                       // WIDTH (m)
                | K_REFERENCE id                       // REFERENCE (only INERTIAL)
                ;

transition : K_TRANSITION id ';' ;                                  // <TRANSITION id>
// <IARC id mission transition><CONDITION/><ACTION/></IARC>
iarc       : K_IARC id ':' id '->' id K_WHEN condition removeAction? K_CLEAR? ';' ;
// A scope after a timer is parsed so that the builder can say it has no meaning there.
condition  : taskStatus (K_SCOPE scope)?                            // onStatus, scope
           | K_TIMER number (K_SCOPE scope)?                        // timer (s)
           | K_SIGNAL id (K_SCOPE scope)?                           // signal
           ;
taskStatus   : K_TODO | K_ASSIGNED | K_DONE | K_CANCELLED ;
scope        : K_TASK | K_MISSION ;
removeAction : K_REMOVE (K_ONE | K_ALL) ;                           // <ACTION remove>
oarc         : K_OARC id ':' id '->' id ';' ;                       // <OARC id transition mission>
tokenElement : K_TOKEN id K_IN id ';' ;                             // <TOKEN id mid>
taskElement  : K_TASK id K_IN id ';' ;                              // <TASK id mid>

// ---- RPL commands --------------------------------------------------------------------
command       : addCommand | deleteCommand | updateCommand ;
addCommand    : K_ADD (K_INTO id ':')? element ;                    // <ADD_ACTION parent>
deleteCommand : K_DELETE elementKind? id ';' ;                      // <DELETE_ACTION id kind>
// <UPDATE_ACTION id>: the grammar takes any element so that the builder can say why
// only primitive missions and input arcs can be updated.
updateCommand : K_UPDATE element ;
elementKind   : K_MISSION | K_TRANSITION | K_IARC | K_OARC | K_TOKEN | K_TASK ;

// ---- words ---------------------------------------------------------------------------
id     : NUMBER | IDENT | quoted ;                  // ids are strings: 7, border, "a b"
quoted : STRING | BAD_STRING ;                      // BAD_STRING: unterminated, reported
number : NUMBER ;

// ---- lexer ---------------------------------------------------------------------------
// Keywords (reserved, lower case). Listed before IDENT so that they win.
K_MCL        : 'mcl' ;
K_RPL        : 'rpl' ;
K_MISSION    : 'mission' ;
K_TRANSITION : 'transition' ;
K_IARC       : 'iarc' ;
K_OARC       : 'oarc' ;
K_TOKEN      : 'token' ;
K_TASK       : 'task' ;
K_VISIT      : 'visit' ;
K_SWEEP      : 'sweep' ;
K_LOITER     : 'loiter' ;
K_PATROL     : 'patrol' ;
K_POINT      : 'point' ;
K_LINE       : 'line' ;
K_AREA       : 'area' ;
K_ALT        : 'alt' ;
K_RADIUS     : 'radius' ;
K_WIDTH      : 'width' ;
K_REFERENCE  : 'reference' ;
K_WHEN       : 'when' ;
K_SCOPE      : 'scope' ;
K_TIMER      : 'timer' ;
K_REMOVE     : 'remove' ;
K_ONE        : 'one' ;
K_ALL        : 'all' ;
K_TODO       : 'todo' ;
K_ASSIGNED   : 'assigned' ;
K_DONE       : 'done' ;
K_CANCELLED  : 'cancelled' ;
K_IN         : 'in' ;
K_ADD        : 'add' ;
K_INTO       : 'into' ;
K_DELETE     : 'delete' ;
K_UPDATE     : 'update' ;
K_SIGNAL     : 'signal' ;
K_AT         : 'at' ;
K_CLEAR      : 'clear' ;

LBRACE : '{' ;
RBRACE : '}' ;
LPAREN : '(' ;
RPAREN : ')' ;
COMMA  : ',' ;
SEMI   : ';' ;
COLON  : ':' ;
EQUALS : '=' ;
ARROW  : '->' ;

// A decimal number, as csl::format_number writes it: 7, -120.7679, .5, 1e+20.
NUMBER : [+-]? ( DIGIT+ ('.' DIGIT+)? | '.' DIGIT+ ) ([eE] [+-]? DIGIT+)? ;
IDENT  : [A-Za-z_] [A-Za-z0-9_]* ;
// Escapes \\ \" \n \r \t are decoded (and others rejected) by the builder.
STRING     : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* '"' ;
BAD_STRING : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* ;

LINE_COMMENT  : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
// A block comment that never ends: it cannot contain "*/" and runs to the end of file.
BAD_COMMENT   : '/*' ~[*]* ('*'+ ~[*/] ~[*]*)* '*'* EOF ;
WS            : [ \t\r\n\f]+ -> skip ;
// Anything else: reported (runs merged) by the reader, never seen by the parser.
ERROR_CHAR    : . ;

fragment DIGIT : [0-9] ;
